// `sixdof run`'s launch-relative outputs (issue #14 item 4): the new trajectory.csv columns at
// the end of the header, summary.json's flight figures against the trajectory, the printed
// line, and `--columns` with its errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sixdof/core/sha256.h"
#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

const char* const kDemo = "problems/demo/finner_coast.toml";

/// The number after "key": in a JSON text, at or after the first "after" (an object's key).
double JsonNumber(const std::string& json, const std::string& key, const std::string& after = "") {
  std::size_t at = after.empty() ? 0 : json.find("\"" + after + "\":");
  EXPECT_NE(at, std::string::npos) << after;
  at = json.find("\"" + key + "\":", at);
  EXPECT_NE(at, std::string::npos) << key << " after " << after;
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(json.find(':', at) + 1));
}

/// Index of the largest value (the first of equals).
std::size_t ArgMax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}

TEST(RunOutputsCliTest, LaunchRelativeColumnsComeLastAndStartAtZero) {
  const auto out = FreshTempDir("run_outputs_columns");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --quiet --out " + out.string()).exit_code, 0);
  const CsvTable t = CsvTable::Read(out / "trajectory.csv");
  const std::vector<std::string>& h = t.header();
  // The 45 earlier columns keep their numbers: step_s is still column 45 (1-based).
  ASSERT_EQ(h.size(), 51u);
  EXPECT_EQ(h[0], "time_s");
  EXPECT_EQ(h[42], "range_longitudinal_m");
  EXPECT_EQ(h[43], "range_latitudinal_m");
  EXPECT_EQ(h[44], "step_s");
  const std::vector<std::string> added(h.begin() + 45, h.end());
  EXPECT_EQ(added, (std::vector<std::string>{"north_m", "east_m", "up_m", "downrange_m",
                                             "crossrange_m", "ground_range_m"}));
  for (const std::string& c : added) EXPECT_EQ(t.Column(c).front(), 0.0) << c;
  // The demo flies north (azimuth 0 but for round-off, ~1e-16 rad): downrange is north,
  // crossrange is east.
  EXPECT_NEAR(std::remainder(t.Column("azimuth_deg").front(), 360.0), 0.0, 1e-12);
  EXPECT_NEAR(t.Column("downrange_m").back(), t.Column("north_m").back(), 1e-9);
  EXPECT_NEAR(t.Column("crossrange_m").back(), t.Column("east_m").back(), 1e-9);
  EXPECT_GT(t.Column("downrange_m").back(), 10000.0);
}

TEST(RunOutputsCliTest, SummaryFlightFiguresAreThoseOfTheTrajectory) {
  // Output every 0.5 s: the figures are rows of trajectory.csv, and the apogee is within the
  // output resolution of the finely sampled one (every 0.01 s).
  const auto coarse = FreshTempDir("run_outputs_coarse");
  const CommandResult r = RunSixdof(std::string("run ") + kDemo + " --set output.every_s=0.5 --out " +
                                    coarse.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = CsvTable::Read(coarse / "trajectory.csv");
  const std::string json = ReadFile(coarse / "summary.json");
  const std::vector<double>& time = t.Column("time_s");
  const std::size_t top = ArgMax(t.Column("altitude_m"));
  EXPECT_EQ(JsonNumber(json, "altitude_m", "apogee"), t.Column("altitude_m")[top]);
  EXPECT_EQ(JsonNumber(json, "time_s", "apogee"), time[top]);
  EXPECT_EQ(JsonNumber(json, "downrange_m", "apogee"), t.Column("downrange_m")[top]);
  const std::size_t last = t.rows() - 1;
  for (const char* c : {"time_s", "latitude_deg", "longitude_deg", "north_m", "east_m",
                        "downrange_m", "crossrange_m", "ground_range_m", "flight_path_angle_deg"}) {
    EXPECT_EQ(JsonNumber(json, c, "impact"), t.Column(c)[last]) << c;
  }
  EXPECT_EQ(JsonNumber(json, "speed_mps", "impact"), t.Column("speed_earth_mps")[last]);
  EXPECT_EQ(JsonNumber(json, "flight_time_s"), time[last] - time[0]);
  for (const auto& [key, column] : {std::pair{"max_mach", "mach"},
                                    std::pair{"max_dynamic_pressure_pa", "dynamic_pressure_pa"}}) {
    const std::size_t i = ArgMax(t.Column(column));
    EXPECT_EQ(JsonNumber(json, "value", key), t.Column(column)[i]) << key;
    EXPECT_EQ(JsonNumber(json, "time_s", key), time[i]) << key;
  }
  // The printed line: apogee, impact downrange and crossrange, flight time.
  for (const char* word : {"apogee ", " m downrange, ", " m crossrange, flight time "}) {
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
  }

  const auto fine = FreshTempDir("run_outputs_fine");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --quiet --out " + fine.string()).exit_code, 0);
  const double apogee_fine = JsonNumber(ReadFile(fine / "summary.json"), "altitude_m", "apogee");
  const double apogee_coarse = JsonNumber(json, "altitude_m", "apogee");
  // A sample within dt / 2 of the apogee is below it by at most g (dt / 2)^2 / 2 = 0.31 m.
  EXPECT_LE(apogee_coarse, apogee_fine + 1e-6);
  EXPECT_LT(apogee_fine - apogee_coarse, 9.81 * 0.25 * 0.25 / 2.0);
}

TEST(RunOutputsCliTest, ColumnsSelectsTheColumnsInTheOrderGivenAfterTime) {
  const auto full = FreshTempDir("run_outputs_all");
  const auto some = FreshTempDir("run_outputs_some");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --quiet --out " + full.string()).exit_code, 0);
  const CommandResult r = RunSixdof(std::string("run ") + kDemo + " --quiet --out " + some.string() +
                                    " --columns downrange_m,altitude_m,time_s,mach");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable a = CsvTable::Read(full / "trajectory.csv");
  const CsvTable b = CsvTable::Read(some / "trajectory.csv");
  EXPECT_EQ(b.header(), (std::vector<std::string>{"time_s", "downrange_m", "altitude_m", "mach"}));
  ASSERT_EQ(b.rows(), a.rows());
  for (const std::string& c : b.header()) EXPECT_EQ(b.Column(c), a.Column(c)) << c;
  // summary.json does not depend on the selection (but for the wall time).
  EXPECT_EQ(WithoutRunLines(ReadFile(some / "summary.json")), WithoutRunLines(ReadFile(full / "summary.json")));
}

TEST(RunOutputsCliTest, AnUnknownOrRepeatedColumnIsBadInput) {
  const auto dir = FreshTempDir("run_outputs_bad");
  const CommandResult unknown = RunSixdof(std::string("run ") + kDemo + " --out " +
                                          (dir / "a").string() + " --columns altitude_m,downrange");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--columns = downrange"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("did you mean downrange_m?"), std::string::npos) << unknown.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  const CommandResult far = RunSixdof(std::string("run ") + kDemo + " --out " +
                                      (dir / "b").string() + " --columns zzzzzzzz");
  EXPECT_EQ(far.exit_code, 2) << far.output;
  EXPECT_NE(far.output.find("one of time_s altitude_m"), std::string::npos) << far.output;
  const CommandResult twice = RunSixdof(std::string("run ") + kDemo + " --out " +
                                        (dir / "c").string() + " --columns mach,mach");
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("each column once"), std::string::npos) << twice.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "c"));
}

TEST(RunOutputsCliTest, SummaryJsonHasTheProvenanceOfTheRun) {
  const auto out = FreshTempDir("run_outputs_provenance");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --quiet --out " + out.string()).exit_code, 0);
  const std::string json = ReadFile(out / "summary.json");
  EXPECT_NE(json.find("\"provenance\": {"), std::string::npos) << json.substr(0, 600);
  EXPECT_NE(json.find("\"git\": \""), std::string::npos);
  EXPECT_NE(json.find("\"command_line\": \"" + CliPath().string() + " run " + kDemo + " --quiet --out"), std::string::npos)
      << json.substr(0, 800);
  // The problem file with its SHA-256, computed here independently of the writer's record.
  EXPECT_NE(json.find("\"path\": \"" + std::string(kDemo) + "\""), std::string::npos);
  EXPECT_NE(json.find("\"sha256\": \"" + Sha256Hex(ReadFile(SourceDir() / kDemo)) + "\""), std::string::npos);
  const CommandResult version = RunSixdof("--version");
  EXPECT_NE(version.output.find(" (git "), std::string::npos) << version.output;
}

}  // namespace
}  // namespace sixdof::testing
