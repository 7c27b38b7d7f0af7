#include "cli/export_command.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/kml_writer.h"
#include "cli/result_text.h"
#include "cli/plot_montecarlo_data.h"
#include "cli/validators.h"
#include "sixdof/core/error.h"
#include "sixdof/core/output_set.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/input_file.h"
#include "sixdof/montecarlo/load_montecarlo.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxLinePoints = 5000;  // Google Earth draws longer lines slowly
const char* const kTrajectoryWhat = "trajectory.csv written by sixdof run";
const char* const kSamplesWhat = "samples.csv written by sixdof montecarlo";

/// Every row's latitude, longitude and altitude of trajectory.csv (read line by line: it may
/// be long); InputError naming the file, line and column when it is missing or malformed.
std::vector<GeoPoint> ReadTrajectory(const fs::path& file) {
  if (!fs::is_regular_file(file))
    throw InputError(InputIssue{file.string(), "", 0, "",
                                std::string(kTrajectoryWhat) + " (the file does not exist)"});
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line))
    throw InputError(InputIssue{file.string(), "", 1, "", std::string(kTrajectoryWhat) + " (empty or unreadable)"});
  const std::vector<std::string> header = SplitCsvLine(line);
  const char* const names[3] = {"latitude_deg", "longitude_deg", "altitude_m"};
  std::size_t columns[3] = {0, 0, 0};
  std::vector<InputIssue> issues;
  for (int k = 0; k < 3; ++k) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != names[k]) ++i;
    columns[k] = i;
    if (i == header.size())
      issues.push_back({file.string(), names[k], 1, "",
                        std::string("a column of that name in the header (") + kTrajectoryWhat + ")"});
  }
  if (!issues.empty()) throw InputError(issues);
  std::vector<GeoPoint> points;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    double value[3];
    for (int k = 0; k < 3; ++k) {
      const std::string cell = columns[k] < fields.size() ? fields[columns[k]] : std::string();
      if (!ParseFiniteNumber(cell, &value[k]))
        throw InputError(InputIssue{file.string(), names[k], number, cell,
                                    std::string("a finite number in every row (") + kTrajectoryWhat + ")"});
    }
    points.push_back({value[0], value[1], value[2]});
  }
  if (points.empty())
    throw InputError(InputIssue{file.string(), "", 2, "",
                                std::string("a row after the header (") + kTrajectoryWhat + ")"});
  return points;
}


/// The launch site and sphere of a Monte Carlo study, from montecarlo.resolved.toml.
struct Study {
  std::string name;
  double latitude_deg = 0, longitude_deg = 0, radius_m = 6378137.0;
};

Study ReadStudy(const fs::path& dir) {
  const fs::path file = dir / "montecarlo.resolved.toml";
  const MonteCarloSpec spec =
      ParseMonteCarlo(ReadInputFile(file, "montecarlo.resolved.toml written by sixdof montecarlo"), file.string());
  Study study;
  study.name = spec.name.empty() ? FolderName(dir) : spec.name;
  study.latitude_deg = spec.base.initial.latitude_deg;
  study.longitude_deg = spec.base.initial.longitude_deg;
  // The sphere of the metrics (study/metrics.cc): the model's semi-major axis, R_E for a sphere.
  study.radius_m = spec.base.earth.model == "sphere" ? spec.base.earth.radius_m : spec.base.earth.semi_major_axis_m;
  return study;
}

/// A number of a table row, InputError naming the file, line and column when it is not one.
double Number(const fs::path& file, const Row& header, const Row& row, int column, int line, const std::string& what) {
  const auto value = ParseNumber(Text(row, column));
  if (!value || !std::isfinite(*value))
    throw InputError(InputIssue{file.string(), Text(header, column), line, Text(row, column),
                                "a finite number (" + what + ")"});
  return *value;
}

/// The ok samples' impact points of samples.csv (a sample whose point is NaN is left out; one
/// whose dispersed inputs include the launch latitude or longitude is placed about its own).
std::vector<ImpactPoint> ReadImpacts(const fs::path& file, const Study& study) {
  if (!fs::is_regular_file(file))
    throw InputError(InputIssue{file.string(), "", 0, "", std::string(kSamplesWhat) + " (the file does not exist)"});
  std::ifstream in(file, std::ios::binary);
  Row header;
  int line = 1;
  const Row needed = {"sample", "status", "impact_north_m", "impact_east_m"};
  if (!in || !ReadCsvRecord(in, &header, &line) ||
      !std::all_of(needed.begin(), needed.end(), [&](const std::string& c) { return Find(header, c) > 0; }))
    throw InputError(InputIssue{file.string(), "", 1, Join(header),
                                std::string(kSamplesWhat) + " with the columns " + Join(needed) +
                                    " (a study with the metrics impact_north_m and impact_east_m)"});
  const int sample = Find(header, "sample"), status = Find(header, "status");
  const int north = Find(header, "impact_north_m"), east = Find(header, "impact_east_m");
  const int lat = Find(header, "initial.latitude_deg"), lon = Find(header, "initial.longitude_deg");
  std::vector<ImpactPoint> impacts;
  for (Row f; true;) {
    const int at = line;
    if (!ReadCsvRecord(in, &f, &line)) break;
    if (f.size() == 1 && f[0].empty()) continue;  // a blank line
    if (f.size() != header.size())
      throw InputError(InputIssue{file.string(), "", at, Join(f),
                                  std::to_string(header.size()) + " fields, as in the header (" + kSamplesWhat + ")"});
    if (Text(f, status) != "ok") continue;
    ImpactPoint p;
    p.sample = Text(f, sample);
    p.north_m = Cell(f, north), p.east_m = Cell(f, east);
    if (!ParseNumber(Text(f, north)) || !ParseNumber(Text(f, east)))
      throw InputError(InputIssue{file.string(), Text(header, ParseNumber(Text(f, north)) ? east : north), at,
                                  Join(f), std::string("a number, or NaN (") + kSamplesWhat + ")"});
    if (!std::isfinite(p.north_m) || !std::isfinite(p.east_m)) continue;
    const double lat0 = lat > 0 ? Number(file, header, f, lat, at, kSamplesWhat) : study.latitude_deg;
    const double lon0 = lon > 0 ? Number(file, header, f, lon, at, kSamplesWhat) : study.longitude_deg;
    p.where = NorthEastToGeo(lat0, lon0, p.north_m, p.east_m, study.radius_m);
    impacts.push_back(std::move(p));
  }
  return impacts;
}

/// The closed outlines of ellipses.csv (consecutive rows of one source and k_sigma), none
/// without the file.
std::vector<EllipseLine> ReadEllipses(const fs::path& file, const Study& study) {
  std::vector<EllipseLine> ellipses;
  if (!fs::exists(file)) return ellipses;
  const std::string what = "ellipses.csv written by sixdof montecarlo";
  Row header;
  const std::vector<Row> rows = ReadTable(file, {"source", "k_sigma", "north_m", "east_m"}, what, &header);
  const int source = Find(header, "source"), k = Find(header, "k_sigma");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int line = static_cast<int>(i) + 2;
    Number(file, header, rows[i], k, line, what);
    const double n = Number(file, header, rows[i], Find(header, "north_m"), line, what);
    const double e = Number(file, header, rows[i], Find(header, "east_m"), line, what);
    if (ellipses.empty() || ellipses.back().source != Text(rows[i], source) ||
        ellipses.back().k_sigma != Text(rows[i], k))
      ellipses.push_back({Text(rows[i], source), Text(rows[i], k), {}});
    ellipses.back().outline.push_back(NorthEastToGeo(study.latitude_deg, study.longitude_deg, n, e, study.radius_m));
  }
  return ellipses;
}

/// The mean points of point.csv, none without the file.
std::vector<MeanPoint> ReadMeans(const fs::path& file, const Study& study) {
  std::vector<MeanPoint> means;
  if (!fs::exists(file)) return means;
  const std::string what = "point.csv written by sixdof montecarlo";
  Row header;
  const std::vector<Row> rows = ReadTable(file, {"source", "mean_north_m", "mean_east_m", "cep_m"}, what, &header);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int line = static_cast<int>(i) + 2;
    MeanPoint m;
    m.source = Text(rows[i], Find(header, "source"));
    m.north_m = Number(file, header, rows[i], Find(header, "mean_north_m"), line, what);
    m.east_m = Number(file, header, rows[i], Find(header, "mean_east_m"), line, what);
    m.cep_m = Text(rows[i], Find(header, "cep_m"));
    m.where = NorthEastToGeo(study.latitude_deg, study.longitude_deg, m.north_m, m.east_m, study.radius_m);
    means.push_back(std::move(m));
  }
  return means;
}

/// Writes `text` as the one file `out` (its folder is created if needed; nothing else in it
/// is touched).
void WriteAlone(const fs::path& out, std::string text) {
  if (out.filename().empty() || fs::is_directory(out))
    throw InputError(InputIssue{"", "--out", 0, out.string(), "a file name (FILE.kml), not a folder"});
  OutputSet files(out.has_parent_path() ? out.parent_path() : fs::path("."), OutputSet::Ownership::kFiles);
  files.Add(out.filename(), std::move(text));
  files.Commit();
}

int ExportRunKml(const fs::path& dir, const ExportOptions& options) {
  const std::vector<GeoPoint> rows = ReadTrajectory(dir / "trajectory.csv");
  TrajectoryKml kml;
  kml.name = ResultName(dir, "summary.json", "problem");
  kml.source = dir.string();
  kml.rows = rows.size();
  for (const std::size_t i : ThinIndices(rows.size(), kMaxLinePoints)) kml.line.push_back(rows[i]);
  const fs::path out = options.out_file.empty() ? dir / "trajectory.kml" : fs::path(options.out_file);
  WriteAlone(out, FormatTrajectoryKml(kml));
  if (!options.quiet)
    std::cout << "sixdof export kml: wrote " << out.string() << ": the trajectory, " << kml.line.size()
              << " points of " << kml.rows << " rows\n";
  return kExitOk;
}

int ExportMonteCarloKml(const fs::path& dir, const ExportOptions& options) {
  const Study study = ReadStudy(dir);
  DispersionKml kml;
  kml.name = study.name;
  kml.source = dir.string();
  kml.launch = {study.latitude_deg, study.longitude_deg, 0.0};
  kml.impacts = ReadImpacts(dir / "samples.csv", study);
  kml.ellipses = ReadEllipses(dir / "ellipses.csv", study);
  kml.means = ReadMeans(dir / "point.csv", study);
  const fs::path out = options.out_file.empty() ? dir / "impacts.kml" : fs::path(options.out_file);
  WriteAlone(out, FormatDispersionKml(kml));
  if (!options.quiet)
    std::cout << "sixdof export kml: wrote " << out.string() << ": " << kml.impacts.size()
              << " impact points, " << kml.ellipses.size() << " ellipses, " << kml.means.size()
              << " mean points\n";
  return kExitOk;
}

}  // namespace

void SetUpExportCommand(CLI::App& app, ExportOptions& options) {
  CLI::App* cmd = app.add_subcommand("export", "Convert a result folder to another format (kml: Google Earth).");
  cmd->require_subcommand(1);
  CLI::App* kml = cmd->add_subcommand(
      "kml", "Google Earth KML 2.2 of a result folder: the trajectory of `sixdof run` (3-D line, launch "
             "and impact points), or the impact points, 1/2/3-sigma ellipses and mean points of "
             "`sixdof montecarlo`.");
  kml->add_option("result_dir", options.result_dir,
                  "Result folder of sixdof run (trajectory.csv) or sixdof montecarlo (samples.csv)")
      ->required();
  kml->add_option("--out", options.out_file,
                  "KML file to write (default: RESULT_DIR/trajectory.kml, or RESULT_DIR/impacts.kml for "
                  "a Monte Carlo folder); nothing else in its folder is touched")
      ->check(NonEmpty());
  kml->add_flag("--quiet", options.quiet, "Print nothing but errors");
  kml->parse_complete_callback([&options] { options.format = "kml"; });
}

int RunExportCommand(const ExportOptions& options) {
  const fs::path dir(options.result_dir);
  if (options.format != "kml") return kExitInputError;  // CLI11 requires the format subcommand
  if (!fs::is_directory(dir))
    throw InputError(InputIssue{dir.string(), "", 0, "",
                                "a result folder written by sixdof run or sixdof montecarlo (no such folder)"});
  if (fs::exists(dir / "samples.csv") || fs::exists(dir / "montecarlo.resolved.toml"))
    return ExportMonteCarloKml(dir, options);
  if (fs::exists(dir / "trajectory.csv")) return ExportRunKml(dir, options);
  throw InputError(InputIssue{dir.string(), "", 0, "",
                              "a result folder of sixdof run (with trajectory.csv) or of sixdof montecarlo "
                              "(with samples.csv and montecarlo.resolved.toml); it holds neither "
                              "trajectory.csv nor samples.csv"});
}

}  // namespace sixdof::cli
