// Weather input in the problem file: [atmosphere.sounding] from a file or inline, its resolved
// copy, the checks that name its keys and elements, wind.model = "sounding", [wind] from a CSV
// file, and the models BuildScenario makes of them.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "sixdof/core/error.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/problem/write_problem.h"
#include "support/input_messages.h"
#include "support/temp_dir.h"

namespace sixdof {
namespace {

using testing::Contains;
using testing::FormatIssues;
using testing::IssuesOf;
using testing::JoinItems;

constexpr const char* kBase =
    "[vehicle]\nmass_kg = 1.0\ninertia_x_kgm2 = 0.1\ninertia_y_kgm2 = 1.0\ninertia_z_kgm2 = 1.0\n"
    "[aero]\nreference_area_m2 = 0.01\n[termination]\ntime_s = 10.0\n[initial]\naltitude_m = 100.0\n";

constexpr const char* kCsv =
    "geopotential_height_m,pressure_hpa,temperature_c,dewpoint_c,wind_speed_mps,wind_direction_deg\n"
    "50,1005.0,16.0,11.0,4.0,270\n"
    "1000,898.0,9.5,4.0,10.0,0\n"
    "3000,705.0,-3.0,-12.0,20.0,90\n";

/// A problem in a temporary folder with the sounding csv beside it.
class WeatherProblemTest : public ::testing::Test {
 protected:
  WeatherProblemTest() : dir_("weather_problem") { dir_.Write("s.csv", kCsv); }

  std::filesystem::path Write(const std::string& extra) {
    return dir_.Write("p.toml", std::string(kBase) + extra);
  }
  std::string Errors(const std::string& extra) {
    const auto file = Write(extra);
    return FormatIssues(IssuesOf([&] { ValidateProblem(LoadProblem(file)); }));
  }

  testing::TempDir dir_;
};

constexpr const char* kSounding =
    "[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\nfile = \"s.csv\"\n"
    "[wind]\nmodel = \"sounding\"\n";

TEST_F(WeatherProblemTest, SoundingFileIsReadAndWrittenBackInline) {
  const ProblemSpec spec = LoadProblem(Write(kSounding));
  ValidateProblem(spec);
  ASSERT_TRUE(spec.atmosphere.sounding);
  const SoundingSpec& s = *spec.atmosphere.sounding;
  EXPECT_EQ(s.pressure_pa, (std::vector<double>{100500.0, 89800.0, 70500.0}));
  EXPECT_EQ(s.wind_direction_deg, (std::vector<double>{270.0, 0.0, 90.0}));
  EXPECT_EQ(s.blend_depth_m, 5000.0);
  const std::string resolved = FormatResolvedProblem(spec);
  EXPECT_TRUE(Contains(resolved, "\n[atmosphere.sounding]\n# Read from "));
  EXPECT_TRUE(Contains(resolved, "s.csv (csv)\n"));
  EXPECT_TRUE(Contains(resolved, "pressure_pa = [100500.0, 89800.0, 70500.0]"));
  EXPECT_FALSE(Contains(resolved, "file = "));
  const ProblemSpec again = ParseProblem(resolved, "resolved.toml");
  EXPECT_EQ(JoinItems(DifferingPaths(ProblemSchema(), &spec, &again)), "");
  // Read again it is inline: the same section without the comment naming the file.
  const auto section = [](const std::string& text) {
    return text.substr(text.find("\n[atmosphere.sounding]\n"));
  };
  std::string expected = section(resolved);
  const std::size_t comment = expected.find("# Read from ");
  expected.erase(comment, expected.find('\n', comment) + 1 - comment);
  EXPECT_EQ(section(FormatResolvedProblem(again)), expected);
}

TEST_F(WeatherProblemTest, ProblemsWithoutWeatherWriteNothingNew) {
  const ProblemSpec spec = LoadProblem(Write(""));
  const std::string resolved = FormatResolvedProblem(spec);
  EXPECT_FALSE(Contains(resolved, "[atmosphere.sounding]"));
  EXPECT_FALSE(Contains(resolved, "geopotential_height_m"));
  EXPECT_FALSE(Contains(resolved, "\nfile = "));
}

TEST_F(WeatherProblemTest, ScenarioFliesTheSoundingAndItsWinds) {
  const ProblemSpec spec = LoadProblem(Write(kSounding));
  const Scenario<double> scenario = BuildScenario<double>(spec);
  const AtmosphereModel& atmosphere = scenario.model.atmosphere;
  ASSERT_EQ(atmosphere.kind, AtmosphereKind::kSounding);
  EXPECT_NEAR(atmosphere.MinAltitudeM(), 50.0004, 1e-4);  // the lowest level, geometric
  EXPECT_DOUBLE_EQ(atmosphere.Calc(atmosphere.MinAltitudeM()).pressure_pa, 100500.0);
  // From 270 deg (west): toward the east. At 1000 m' from the north: toward the south.
  const double z1000 = 1000.0 * 6356766.0 / (6356766.0 - 1000.0);
  EXPECT_NEAR(scenario.model.wind.CalcVelocityNed(atmosphere.MinAltitudeM()).y(), 4.0, 1e-12);
  EXPECT_NEAR(scenario.model.wind.CalcVelocityNed(z1000).x(), -10.0, 1e-9);
  EXPECT_NEAR(scenario.model.wind.CalcVelocityNed(20000.0).y(), -20.0, 1e-12);  // held above
}

TEST_F(WeatherProblemTest, InlineLevelsAreCheckedByKeyAndElement) {
  const std::string errors = Errors(
      "[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
      "geopotential_height_m = [0.0, 500.0, 400.0]\n"
      "pressure_pa = [90000.0, 95000.0, 80000.0]\n"
      "temperature_k = [280.0, 278.0, -1.0]\n");
  EXPECT_TRUE(Contains(errors, "p.toml:15: atmosphere.sounding.geopotential_height_m = 400.0: "
                               "expected a height above the level before; element 2 (element 1: 500.0)"));
  EXPECT_TRUE(Contains(errors, "p.toml:16: atmosphere.sounding.pressure_pa = 95000.0: expected a "
                               "pressure below the level before's (pressure falls with height); "
                               "element 1 (element 0: 90000.0)"));
  EXPECT_TRUE(Contains(errors, "p.toml:17: atmosphere.sounding.temperature_k = -1.0: expected a "
                               "temperature above absolute zero (> 0 K); element 2"));
  EXPECT_TRUE(Contains(Errors("[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
                              "geopotential_height_m = [0.0, 500.0]\npressure_pa = [9e4]\n"
                              "temperature_k = [280.0, 278.0]\n"),
                       "atmosphere.sounding.pressure_pa (missing): expected one pressure per "
                       "level (2); found 1"));
}

TEST_F(WeatherProblemTest, ModelsAndSoundingMustGoTogether) {
  EXPECT_TRUE(Contains(Errors("[atmosphere]\nmodel = \"sounding\"\n"),
                       "p.toml:13: atmosphere.model = \"sounding\": expected an "
                       "[atmosphere.sounding] table"));
  EXPECT_TRUE(Contains(Errors("[atmosphere.sounding]\nfile = \"s.csv\"\n"),
                       "p.toml:12: atmosphere.sounding = [atmosphere.sounding]: expected no "
                       "sounding with atmosphere.model = \"us1976\""));
  EXPECT_TRUE(Contains(Errors("[wind]\nmodel = \"sounding\"\n"),
                       "wind.model = \"sounding\": expected atmosphere.model = \"sounding\" with winds"));
  EXPECT_TRUE(Contains(Errors("[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"),
                       "expected a sounding: file = \"<path>\""));
  EXPECT_TRUE(Contains(Errors("[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
                              "file = \"s.csv\"\npressure_pa = [1.0]\n"),
                       "expected either a file or the inline arrays"));
  EXPECT_TRUE(Contains(Errors("[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
                              "file = \"../outside.csv\"\n"),
                       "atmosphere.sounding.file = \"../outside.csv\": expected a file inside"));
}

TEST_F(WeatherProblemTest, TheSoundingStartsAtItsLowestLevel) {
  const std::string low = testing::ReplaceFirst(kBase, "altitude_m = 100.0", "altitude_m = 10.0");
  const auto file = dir_.Write("low.toml", low + kSounding);
  EXPECT_TRUE(Contains(FormatIssues(IssuesOf([&] { ValidateProblem(LoadProblem(file)); })),
                       "initial.altitude_m = 10.0: expected an altitude within the range of "
                       "atmosphere.model = \"sounding\", 50.00039"));
}

TEST_F(WeatherProblemTest, FileBadLinesAreNamedInTheSoundingFile) {
  dir_.Write("bad.csv", "geopotential_height_m,pressure_pa,temperature_k\n0,1e5,280\n10,1.1e5,280\n");
  const std::string errors = Errors(
      "[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\nfile = \"bad.csv\"\n");
  EXPECT_TRUE(Contains(errors, "bad.csv:3: sounding column pressure_pa = 110000: expected a "
                               "pressure below the level before's"));
}

TEST_F(WeatherProblemTest, WindTableFromACsvFile) {
  dir_.Write("w.csv", "altitude_m,speed_mps,from_azimuth_deg\n0,3,90\n2000,9,120\n");
  const ProblemSpec spec =
      LoadProblem(Write("[wind]\nmodel = \"table\"\nfile = \"w.csv\"\n"));
  ValidateProblem(spec);
  EXPECT_EQ(spec.wind.altitude_m, (std::vector<double>{0.0, 2000.0}));
  EXPECT_EQ(spec.wind.from_azimuth_deg_table, (std::vector<double>{90.0, 120.0}));
  const std::string resolved = FormatResolvedProblem(spec);
  EXPECT_TRUE(Contains(resolved, "speed_mps_table = [3.0, 9.0]"));
  const ProblemSpec again = ParseProblem(resolved, "r.toml");
  EXPECT_EQ(JoinItems(DifferingPaths(ProblemSchema(), &spec, &again)), "");
  EXPECT_TRUE(Contains(Errors("[wind]\nmodel = \"constant\"\nfile = \"w.csv\"\n"),
                       "wind.file = \"w.csv\": expected wind.model = \"table\" with a wind table file"));
  EXPECT_TRUE(Contains(Errors("[wind]\nmodel = \"table\"\nfile = \"w.csv\"\naltitude_m = [0.0, 1.0]\n"),
                       "expected either wind.file or the inline table"));
  EXPECT_TRUE(Contains(Errors("[wind]\nmodel = \"table\"\nfile = \"missing.csv\"\n"),
                       "expected an existing wind table file"));
}

}  // namespace
}  // namespace sixdof

namespace sixdof {
namespace {

// --set reaches the problem's scalars, not the keys of a table read as a whole: a key of
// [atmosphere.sounding] is named as such (it used to be "unknown", with itself as suggestion).
TEST_F(WeatherProblemTest, SetOnASoundingKeySaysItIsATableKey) {
  const auto file = Write(kSounding);
  const std::string known = FormatIssues(
      IssuesOf([&] { LoadProblem(file, {"atmosphere.sounding.blend_depth_m=500"}); }));
  EXPECT_TRUE(Contains(known, "--set atmosphere.sounding.blend_depth_m = 500: expected a key --set "
                              "reaches: blend_depth_m is a key of the [atmosphere.sounding] table"))
      << known;
  const std::string typo = FormatIssues(
      IssuesOf([&] { LoadProblem(file, {"atmosphere.sounding.blend_dept_m=500"}); }));
  EXPECT_TRUE(Contains(typo, "did you mean atmosphere.sounding.blend_depth_m?")) << typo;
}

}  // namespace
}  // namespace sixdof
