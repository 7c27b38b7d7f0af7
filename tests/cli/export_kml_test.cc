// `sixdof export kml` as a user meets it: the KML of a run folder (a 3-D line whose first and
// last points are trajectory.csv's, thinned to at most 5000 points), a name with XML special
// characters escaped, a Monte Carlo folder (each ok sample's impact point converts back to its
// impact_north_m / impact_east_m), and bad input (exit 2, nothing written). The KML is read
// back by a small XML reader here (tags balanced, entities known), not by a library.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "support/csv_table.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

const char* const kDemo = "problems/demo/finner_coast.toml";

/// "" when every tag of `xml` is closed in order and every '&' starts a known entity; else
/// what is wrong.
std::string CheckWellFormed(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '&') {
      const std::size_t semi = xml.find(';', i);
      const std::string entity = semi == std::string::npos ? "" : xml.substr(i, semi - i + 1);
      if (!std::set<std::string>{"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}.count(entity))
        return "a bare '&' at " + std::to_string(i);
      continue;
    }
    if (xml[i] == '>') return "a bare '>' at " + std::to_string(i);
    if (xml[i] != '<') continue;
    if (xml.compare(i, 4, "<!--") == 0 || xml.compare(i, 2, "<?") == 0) {
      const bool comment = xml[i + 1] == '!';
      const std::size_t end = xml.find(comment ? "-->" : "?>", i + 2);
      if (end == std::string::npos) return "an unclosed comment or declaration";
      if (comment && xml.substr(i + 4, end - i - 4).find("--") != std::string::npos) return "'--' in a comment";
      i = end + (comment ? 2 : 1);
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return "an unclosed tag at " + std::to_string(i);
    std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "a '<' inside a tag at " + std::to_string(i);
    i = end;
    if (tag.back() == '/') continue;  // <a/>
    const bool closing = tag.front() == '/';
    tag = tag.substr(closing ? 1 : 0, tag.find_first_of(" \t\n") - (closing ? 1 : 0));
    if (!closing) {
      open.push_back(tag);
    } else if (open.empty() || open.back() != tag) {
      return "</" + tag + "> closes <" + (open.empty() ? "" : open.back()) + ">";
    } else {
      open.pop_back();
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> is not closed";
}

/// The inner texts of the elements <tag>...</tag> of `xml` (not nested in one another).
std::vector<std::string> Elements(const std::string& xml, const std::string& tag) {
  std::vector<std::string> found;
  const std::string begin = "<" + tag + ">", end = "</" + tag + ">";
  for (std::size_t at = xml.find(begin); at != std::string::npos; at = xml.find(begin, at)) {
    const std::size_t from = at + begin.size(), to = xml.find(end, from);
    if (to == std::string::npos) break;
    found.push_back(xml.substr(from, to - from));
    at = to;
  }
  return found;
}

/// The text of the first <tag> inside `xml`, "" without one.
std::string First(const std::string& xml, const std::string& tag) {
  const std::vector<std::string> all = Elements(xml, tag);
  return all.empty() ? "" : all.front();
}

struct Point {
  double lon = NAN, lat = NAN, alt = NAN;
};

/// The lon,lat,alt tuples of a <coordinates> text.
std::vector<Point> Coordinates(const std::string& text) {
  std::vector<Point> points;
  std::istringstream in(text);
  for (std::string tuple; in >> tuple;) {
    Point p;
    char c1 = 0, c2 = 0;
    std::istringstream t(tuple);
    t >> p.lon >> c1 >> p.lat >> c2 >> p.alt;
    EXPECT_TRUE(t && c1 == ',' && c2 == ',') << tuple;
    points.push_back(p);
  }
  return points;
}

/// The Placemark whose <name> is `name` ("" when none is).
std::string PlacemarkNamed(const std::string& kml, const std::string& name) {
  for (const std::string& p : Elements(kml, "Placemark"))
    if (First(p, "name") == name) return p;
  return "";
}

std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) names.insert(entry.path().lexically_relative(dir));
  return names;
}

void ExpectSamePoint(const Point& kml, const CsvTable& t, std::size_t row) {
  EXPECT_NEAR(kml.lat, t.Column("latitude_deg")[row], 1e-9) << row;
  EXPECT_NEAR(kml.lon, t.Column("longitude_deg")[row], 1e-9) << row;
  EXPECT_NEAR(kml.alt, t.Column("altitude_m")[row], 1e-9) << row;
}

TEST(ExportKmlTest, RunFolderGivesTheTrajectoryLineWithLaunchAndImpact) {
  const fs::path out = FreshTempDir("kml_run");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --out " + out.string()).exit_code, 0);
  const std::set<std::string> before = Listing(out);
  const std::string manifest = ReadFile(out / ".sixdof-outputs");
  const CommandResult r = RunSixdof("export kml " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::set<std::string> after = Listing(out);
  EXPECT_EQ(after.erase("trajectory.kml"), 1u);
  EXPECT_EQ(after, before) << "only trajectory.kml is added";
  EXPECT_EQ(ReadFile(out / ".sixdof-outputs"), manifest);

  const std::string kml = ReadFile(out / "trajectory.kml");
  EXPECT_EQ(CheckWellFormed(kml), "");
  EXPECT_EQ(kml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">", 0), 0u);
  EXPECT_EQ(First(First(kml, "Document"), "name"), "finner_coast");
  EXPECT_NE(kml.find("EGM96"), std::string::npos) << "the comment on heights";
  const CsvTable t = CsvTable::Read(out / "trajectory.csv");
  const std::string line = PlacemarkNamed(kml, "finner_coast");
  ASSERT_NE(line, "");
  EXPECT_EQ(First(line, "altitudeMode"), "absolute");
  const std::vector<Point> points = Coordinates(First(line, "coordinates"));
  ASSERT_EQ(points.size(), std::min<std::size_t>(t.rows(), 5000));
  ExpectSamePoint(points.front(), t, 0);
  ExpectSamePoint(points.back(), t, t.rows() - 1);
  for (const auto& [name, row] : {std::pair{"launch", std::size_t{0}}, std::pair{"impact", t.rows() - 1}}) {
    const std::vector<Point> p = Coordinates(First(PlacemarkNamed(kml, name), "coordinates"));
    ASSERT_EQ(p.size(), 1u) << name;
    ExpectSamePoint(p[0], t, row);
  }
}

TEST(ExportKmlTest, NameIsEscapedAndALongLineIsThinned) {
  const fs::path out = FreshTempDir("kml_name");
  // 0.002 s spacing: more than 5000 rows.
  const CommandResult run = RunSixdof(std::string("run ") + kDemo + " --out " + out.string() +
                                      " --set output.every_s=0.002 --set 'problem.name=a<b&c>\"q\"'\\''x'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path file = out / "elsewhere" / "flight.kml";
  const CommandResult r = RunSixdof("export kml " + out.string() + " --out " + file.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  EXPECT_FALSE(fs::exists(out / "trajectory.kml"));
  EXPECT_EQ(Listing(out / "elsewhere"), std::set<std::string>{"flight.kml"});
  const std::string kml = ReadFile(file);
  EXPECT_EQ(CheckWellFormed(kml), "");
  const std::string escaped = "a&lt;b&amp;c&gt;&quot;q&quot;&apos;x";
  EXPECT_EQ(First(First(kml, "Document"), "name"), escaped);
  EXPECT_EQ(kml.find("a<b"), std::string::npos);
  const CsvTable t = CsvTable::Read(out / "trajectory.csv");
  ASSERT_GT(t.rows(), 5000u);
  const std::vector<Point> points = Coordinates(First(PlacemarkNamed(kml, escaped), "coordinates"));
  ASSERT_EQ(points.size(), 5000u);
  ExpectSamePoint(points.front(), t, 0);
  ExpectSamePoint(points.back(), t, t.rows() - 1);
}

/// [base.initial] `key` of a resolved Monte Carlo file (a line scan).
double BaseInitial(const std::string& toml, const std::string& key) {
  std::istringstream in(toml);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("[", 0) == 0) inside = line.rfind("[base.initial]", 0) == 0;
    if (inside && line.rfind(key + " = ", 0) == 0) return std::stod(line.substr(key.size() + 3));
  }
  return NAN;
}

TEST(ExportKmlTest, MonteCarloImpactsConvertBackToNorthEast) {
  const fs::path out = FreshTempDir("kml_mc");
  const CommandResult mc = RunSixdof("montecarlo problems/montecarlo/demo_impact/montecarlo.toml --samples 20 "
                                     "--no-plots --quiet --out " + out.string());
  ASSERT_EQ(mc.exit_code, 0) << mc.output;
  const CommandResult r = RunSixdof("export kml " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string kml = ReadFile(out / "impacts.kml");
  EXPECT_EQ(CheckWellFormed(kml), "");
  EXPECT_EQ(First(First(kml, "Document"), "name"), "demo_impact");

  const std::string resolved = ReadFile(out / "montecarlo.resolved.toml");
  const double lat0 = BaseInitial(resolved, "latitude_deg") * M_PI / 180;
  const double lon0 = BaseInitial(resolved, "longitude_deg") * M_PI / 180;
  ASSERT_TRUE(std::isfinite(lat0) && std::isfinite(lon0));
  const std::vector<Point> launch = Coordinates(First(PlacemarkNamed(kml, "launch"), "coordinates"));
  ASSERT_EQ(launch.size(), 1u);
  EXPECT_NEAR(launch[0].lat * M_PI / 180, lat0, 1e-15);
  EXPECT_NEAR(launch[0].lon * M_PI / 180, lon0, 1e-15);

  const CsvTable samples = CsvTable::Read(out / "samples.csv");
  ASSERT_EQ(samples.rows(), 20u);
  for (std::size_t i = 0; i < samples.rows(); ++i) {
    ASSERT_EQ(samples.Text(i, "status"), "ok");
    const std::string p = PlacemarkNamed(kml, "sample " + samples.Text(i, "sample"));
    ASSERT_NE(p, "") << i;
    EXPECT_EQ(First(p, "altitudeMode"), "clampToGround");
    const std::vector<Point> where = Coordinates(First(p, "coordinates"));
    ASSERT_EQ(where.size(), 1u);
    // Haversine distance and initial bearing from the launch point on the metrics' sphere.
    const double R = 6378137.0, p2 = where[0].lat * M_PI / 180, dl = where[0].lon * M_PI / 180 - lon0;
    const double sp = std::sin(0.5 * (p2 - lat0)), sl = std::sin(0.5 * dl);
    const double a = sp * sp + std::cos(lat0) * std::cos(p2) * sl * sl;
    const double range = 2 * R * std::atan2(std::sqrt(a), std::sqrt(1 - a));
    const double bearing = std::atan2(std::sin(dl) * std::cos(p2),
                                      std::cos(lat0) * std::sin(p2) - std::sin(lat0) * std::cos(p2) * std::cos(dl));
    EXPECT_NEAR(range * std::cos(bearing), samples.Column("impact_north_m")[i], 1e-6) << i;
    EXPECT_NEAR(range * std::sin(bearing), samples.Column("impact_east_m")[i], 1e-6) << i;
  }
  int impacts = 0;
  for (const std::string& p : Elements(kml, "Placemark")) impacts += First(p, "name").rfind("sample ", 0) == 0;
  EXPECT_EQ(impacts, 20);
  // The 1/2/3-sigma ellipses of both sources (demo_impact has linear = true), closed, on the ground.
  for (const char* source : {"montecarlo", "linear"}) {
    for (const char* k : {"1", "2", "3"}) {
      const std::string e = PlacemarkNamed(kml, std::string(source) + " " + k + "-sigma");
      ASSERT_NE(e, "") << source << k;
      EXPECT_EQ(First(e, "altitudeMode"), "clampToGround");
      const std::vector<Point> outline = Coordinates(First(e, "coordinates"));
      ASSERT_GT(outline.size(), 10u);
      EXPECT_EQ(outline.front().lat, outline.back().lat);
      EXPECT_EQ(outline.front().lon, outline.back().lon);
    }
    EXPECT_NE(PlacemarkNamed(kml, std::string(source) + " mean"), "") << source;
  }
}

TEST(ExportKmlTest, BadInputExitsTwoAndWritesNothing) {
  const fs::path empty = FreshTempDir("kml_bad_empty");
  CommandResult r = RunSixdof("export kml " + empty.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(empty.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("trajectory.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("samples.csv"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(empty));

  r = RunSixdof("export kml " + (empty / "missing").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no such folder"), std::string::npos) << r.output;

  const fs::path bad = FreshTempDir("kml_bad_csv");
  std::ofstream(bad / "trajectory.csv") << "time_s,lat,longitude_deg,altitude_m\n0,1,2,3\n";
  r = RunSixdof("export kml " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find((bad / "trajectory.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("latitude_deg"), std::string::npos) << r.output;
  std::ofstream(bad / "trajectory.csv") << "time_s,latitude_deg,longitude_deg,altitude_m\n0,1,2,3\n1,x,2,3\n";
  r = RunSixdof("export kml " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("trajectory.csv:3: latitude_deg = x"), std::string::npos) << r.output;
  EXPECT_EQ(Listing(bad), std::set<std::string>{"trajectory.csv"});

  const fs::path mc = FreshTempDir("kml_bad_mc");  // samples.csv without its study
  std::ofstream(mc / "samples.csv") << "sample,status,impact_north_m,impact_east_m\n0,ok,1,2\n";
  r = RunSixdof("export kml " + mc.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("montecarlo.resolved.toml"), std::string::npos) << r.output;
  EXPECT_EQ(Listing(mc), std::set<std::string>{"samples.csv"});
}

}  // namespace
}  // namespace sixdof::testing
