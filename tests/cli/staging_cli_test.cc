// `sixdof run` on the shipped two-stage sounding rocket (issue #13 items 4-6): the events in
// flight order (booster burnout, separation after its delay, upper ignition after its own),
// the stage column, the mass dropped at the separation (the booster's structure and case), the
// resolved copy running to the same bytes, and a separation on the launcher as a status.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/csv_table.h"
#include "support/input_messages.h"
#include "support/reference.h"
#include "support/run_command.h"
#include "support/summary_events.h"
#include "support/temp_dir.h"

namespace sixdof::testing {
namespace {

const std::filesystem::path kTwoStage = "problems/sounding_rocket/two_stage.toml";

TEST(StagingCliTest, TwoStageRocketSeparatesIgnitesAndDropsTheBooster) {
  const TempDir dir("staging_cli");
  const CommandResult r = RunSixdof("run " + (SourceDir() / kTwoStage).string() +
                                    " --quiet --out " + dir.Path("out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = ReadFile(dir.Path("out") / "summary.json");
  const double burnout = EventTime(summary, "burnout_1");
  const double separation = EventTime(summary, "separation_1");
  const double ignition = EventTime(summary, "ignition_2");
  EXPECT_NEAR(burnout, 2.9, 1e-9);                   // the booster's curve ends at 2.9 s
  EXPECT_NEAR(separation, burnout + 0.5, 1e-9);      // separation_delay_s
  EXPECT_NEAR(ignition, separation + 1.0, 1e-9);     // ignition_delay_s
  EXPECT_NEAR(EventTime(summary, "burnout_2"), ignition + 4.2999, 1e-9);  // sr150.eng's end
  EXPECT_LT(EventTime(summary, "rail_exit"), burnout);
  EXPECT_GT(EventTime(summary, "apogee"), ignition);

  const CsvTable t = CsvTable::Read(dir.Path("out") / "trajectory.csv");
  ASSERT_TRUE(t.Has("stage"));
  const std::vector<double>& time = t.Column("time_s");
  const std::vector<double>& stage = t.Column("stage");
  const std::vector<double>& mass = t.Column("mass_kg");
  for (std::size_t i = 1; i < time.size(); ++i) {
    EXPECT_EQ(stage[i], time[i] <= separation ? 1.0 : 2.0) << time[i];
    if (stage[i] == 2.0 && stage[i - 1] == 1.0) {
      // Both sides coast (booster out, upper motor not lit): the booster's structure (33.5 -
      // 22.0 kg) and its empty case (7.5 kg) are gone.
      EXPECT_NEAR(mass[i - 1] - mass[i], 11.5 + 7.5, 1e-9);
    }
  }
  EXPECT_EQ(stage.front(), 1.0);
  EXPECT_EQ(stage.back(), 2.0);
  // The last row: the upper stage's structure and empty case.
  EXPECT_NEAR(mass.back(), 22.0 + 6.5, 1e-9);

  const CommandResult again = RunSixdof("run " + (dir.Path("out") / "problem.resolved.toml").string() +
                                        " --quiet --out " + dir.Path("again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir.Path("out") / "trajectory.csv"),
            ReadFile(dir.Path("again") / "trajectory.csv"));
}

TEST(StagingCliTest, ASeparationOnTheLauncherIsAStatusAndExitThree) {
  const TempDir dir("staging_cli");
  // A long launcher: the stack is still on it when it separates.
  const std::string problem = ReplaceFirst(ReadFile(SourceDir() / kTwoStage), "length_m = 8.0",
                                           "length_m = 5000.0");
  std::filesystem::copy_file(SourceDir() / "problems/sounding_rocket/sr150.eng",
                             dir.Path("sr150.eng"));
  const CommandResult r = RunSixdof("run " + dir.Write("long_rail.toml", problem).string() +
                                    " --quiet --out " + dir.Path("out").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(Contains(ReadFile(dir.Path("out") / "summary.json"),
                       "\"status\": \"separation_on_launcher\""));
}

}  // namespace
}  // namespace sixdof::testing
