// Issue #15 items 3-5: a problem file cannot ask for a run that never ends or exhausts memory.
// Each case is refused before anything is allocated or written (exit 2, the key path, the value
// and what was expected), or — for the wall-time guard — ends with a status (exit 3).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

/// `sixdof run` of the demo problem with the given extra arguments into a fresh folder.
CommandResult RunDemo(const std::string& tag, const std::string& arguments, fs::path* out) {
  *out = FreshTempDir("limits_" + tag);
  fs::remove_all(*out);
  // `timeout`: a hang becomes exit 124, a failure, instead of a stuck test.
  return RunCommand("cd " + SourceDir().string() + " && timeout 120 " + CliPath().string() +
                    " run problems/demo/finner_coast.toml --quiet " + arguments + " --out " +
                    out->string());
}

/// The run is refused: exit 2, the message names `expected_text`, and no folder is written.
void ExpectRefused(const std::string& tag, const std::string& arguments,
                   const std::string& expected_text) {
  fs::path out;
  const CommandResult run = RunDemo(tag, arguments, &out);
  EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
  EXPECT_NE(run.output.find(expected_text), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST(ProblemLimits, AToleranceBelowRoundOffIsRefused) {
  // 1e-300 made DOPRI5 shrink every step to min_step_s: hours for a 0.5 s flight.
  ExpectRefused("rtol", "--set integrator.relative_tolerance=1e-300",
                "integrator.relative_tolerance = 1e-300: expected >= 1e-14");
}

TEST(ProblemLimits, TooManySamplesAreRefusedBeforeAllocation) {
  // 1e9 s at 1e-300 s spacing would be 1e309 rows; 1 s at 1e-7 s is 1e7 + 1 rows.
  ExpectRefused("every", "--set output.every_s=1e-300 --set termination.time_s=1e9",
                "output.every_s = 1e-300: expected a sample spacing giving at most 2000000 samples");
  ExpectRefused("every_1e7", "--set output.every_s=1e-7 --set termination.time_s=1",
                "(this one gives 10000001.0; --max-samples raises the limit)");
  // The flag raises the limit: 10001 samples pass with --max-samples 20000 (and fail at 10000).
  ExpectRefused("every_flag", "--max-samples 10000 --set output.every_s=1e-4 --set termination.time_s=1",
                "at most 10000 samples");
  fs::path out;
  const CommandResult run =
      RunDemo("every_ok", "--max-samples 20000 --set output.every_s=1e-4 --set termination.time_s=1", &out);
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(ProblemLimits, ANonFiniteTableScaleOrConstantIsRefused) {
  // `nan` and `inf` are TOML floats; a --set value is parsed as TOML. A NaN coefficient made
  // every state non-finite after the first step; refused where it is written instead.
  const std::string problem = (SourceDir() / "problems/basic_finner/problem.toml").string();
  for (const std::string& set : {std::string("aero.cldelta.constant=nan"),
                                 std::string("aero.cldelta.scale=inf"),
                                 std::string("aero.cx.scale=nan")}) {
    const fs::path out = FreshTempDir("limits_nonfinite");
    fs::remove_all(out);
    const CommandResult run = RunCommand("timeout 120 " + CliPath().string() + " run " + problem +
                                         " --quiet --set " + set + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << set << "\n" << run.output;
    const std::string path = set.substr(0, set.find('='));
    EXPECT_NE(run.output.find(path + " = "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("finite"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out)) << out;
  }
}

TEST(ProblemLimits, ADensityDeviationAtOrBelowMinusOneIsRefused) {
  ExpectRefused("deviation", "--set atmosphere.density_deviation.constant=-2",
                "atmosphere.density_deviation.constant = -2.0: expected > -1");
}

TEST(ProblemLimits, AnInitialAltitudeOutsideTheAtmosphereModelIsRefused) {
  ExpectRefused("us1976_top", "--set initial.altitude_m=2e6",
                "initial.altitude_m = 2e+06: expected an altitude within the range of "
                "atmosphere.model = \"us1976\"");
  ExpectRefused("ardc_top", "--set atmosphere.model='\"ardc1959\"' --set initial.altitude_m=2e5",
                "atmosphere.model = \"ardc1959\"");
}

TEST(ProblemLimits, ARunOverTheWallTimeLimitEndsWithTimeLimit) {
  // 1e7 fixed RK4 steps (tens of seconds) against a 0.2 s limit: the run stops with a status.
  fs::path out;
  const CommandResult run = RunDemo(
      "time", "--max-run-time 0.2 --set integrator.method='\"rk4\"' --set integrator.step_s=1e-6"
              " --set integrator.max_steps=100000000 --set termination.time_s=10"
              " --set output.every_s=1",
      &out);
  EXPECT_EQ(run.exit_code, 3) << run.output;
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"time_limit\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("--max-run-time"), std::string::npos) << summary;
}

TEST(ProblemLimits, ATableOverTheTablePointLimitIsRefused) {
  // basic_finner's roll-dependent C_l table has 160 grid points.
  const fs::path out = FreshTempDir("limits_table_points");
  fs::remove_all(out);
  const CommandResult run = RunSixdof("run problems/basic_finner/problem.toml --quiet --max-table-points 100 --out " +
                                      out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("problem.toml:52: aero.cl = 160 points: expected a table of at most 100 grid "
                            "points (--max-table-points raises the limit)"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunSixdof("run problems/basic_finner/problem.toml --quiet --max-table-points 160 --set "
                      "termination.time_s=0.1 --out " + out.string()).exit_code, 0);
}

}  // namespace
}  // namespace sixdof::testing
