// Issue #15 item 3: a run whose step cannot advance t in double ends at once with
// step_underflow. At t = 1e16 s the spacing of doubles is 2 s; the final time 1e16 + 10 s
// used to make DOPRI5 retry a rejected last step forever (minutes, without end).

#include <gtest/gtest.h>

#include <filesystem>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

TEST(TimeResolution, AStepThatDoesNotAdvanceTimeEndsTheRunWithStepUnderflow) {
  const fs::path out = FreshTempDir("time_resolution");
  // `timeout` turns a hang into a failure (exit 124) instead of a stuck test (the run takes
  // ~0.1 s; tests never assert on wall time, the limit only separates "ends" from "hangs").
  const CommandResult run = RunCommand(
      "cd " + SourceDir().string() + " && timeout 120 " + CliPath().string() +
      " run problems/demo/finner_coast.toml --quiet --set initial.time_s=1e16"
      " --set termination.time_s=1.000000000000001e16 --out " + out.string());
  EXPECT_EQ(run.exit_code, 3) << run.output;  // a numerical failure (124: it hung)
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"step_underflow\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("does not advance t"), std::string::npos) << summary;
  EXPECT_NE(run.output.find("does not advance t"), std::string::npos) << run.output;
  // The trajectory is written too: the initial state and the state where the run stopped.
  EXPECT_NE(ReadFile(out / "trajectory.csv").find("time_s"), std::string::npos);
}

}  // namespace
}  // namespace sixdof::testing
