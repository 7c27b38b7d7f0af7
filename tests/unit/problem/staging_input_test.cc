// The [[upper_stage]] tables and the motors' stage keys (issue #13 item 4): every bad input
// names the file, line, key path, value and expectation; an upper stage's [vehicle] and [aero]
// get the problem's own checks under their "upper_stage[k]." paths; --set reaches the upper
// stage's keys and tables; the resolved copy writes the stages back and reads the same.

#include <gtest/gtest.h>

#include <string>

#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/problem/write_problem.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

using testing::Contains;
using testing::FormatIssues;
using testing::IssuesOf;
using testing::ReplaceFirst;

const std::string kStaged =
    "[vehicle]\nmass_kg = 20.0\ninertia_x_kgm2 = 0.05\ninertia_y_kgm2 = 4.0\n"
    "inertia_z_kgm2 = 4.0\n"
    "[aero]\nmodel = \"constant\"\nreference_area_m2 = 0.01\n"
    "[[motor]]\ntime_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n"
    "[[motor]]\nstage = 2\nignition_delay_s = 0.5\ntime_s = [0, 8]\nthrust_n = [500, 500]\n"
    "propellant_mass_kg = 2\n"
    "[[upper_stage]]\nseparation_delay_s = 1.0\n"
    "[upper_stage.vehicle]\nmass_kg = 6.0\ninertia_x_kgm2 = 0.01\ninertia_y_kgm2 = 0.8\n"
    "inertia_z_kgm2 = 0.8\n"
    "[upper_stage.aero]\nmodel = \"nol\"\nreference_area_m2 = 0.005\nreference_length_m = 0.08\n"
    "[upper_stage.aero.cx]\nconstant = -0.3\n"
    "[termination]\ntime_s = 30.0\n";

/// The formatted issues of loading and validating `text` (as staged.toml).
std::string Issues(const std::string& text) {
  return FormatIssues(IssuesOf([&] {
    ProblemSpec spec = ParseProblem(text, "staged.toml");
    ValidateProblem(spec);
  }));
}

TEST(StagingInput, AValidStagedProblemReadsItsStages) {
  ProblemSpec spec = ParseProblem(kStaged, "staged.toml");
  ValidateProblem(spec);
  ASSERT_EQ(spec.upper_stages.size(), 1u);
  const UpperStageSpec& u = spec.upper_stages[0];
  EXPECT_EQ(u.separation_delay_s, 1.0);
  EXPECT_EQ(u.vehicle.mass_kg, 6.0);
  EXPECT_EQ(u.aero.model, "nol");
  EXPECT_EQ(u.aero.tables.at("cx").constant, -0.3);
  EXPECT_EQ(u.line, 19);
  EXPECT_EQ(spec.motors[1].stage, 2);
}

TEST(StagingInput, BadStagesNameTheKeyTheLineTheValueAndTheExpectation) {
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "stage = 2", "stage = 3")),
                       "staged.toml:14: motor[2].stage = 3: expected a stage from 1 to 2 (the "
                       "problem has 1 [[upper_stage]] tables)"));
  EXPECT_TRUE(Contains(
      Issues(ReplaceFirst(kStaged, "ignition_delay_s = 0.5", "ignition_time_s = 4.0")),
      "motor[2].ignition_time_s = 4.0: expected left out for a motor of stage 2: it ignites "
      "ignition_delay_s after separation 1"));
  EXPECT_TRUE(Contains(
      Issues(ReplaceFirst(kStaged, "propellant_mass_kg = 5\n",
                          "propellant_mass_kg = 5\nignition_delay_s = 1\n")),
      "motor[1].ignition_delay_s = 1.0: expected left out for a first-stage motor"));
  EXPECT_TRUE(Contains(
      Issues(ReplaceFirst(kStaged, "separation_delay_s = 1.0", "separation_time_s = 5.0")),
      "upper_stage[1].separation_time_s = 5.0: expected a separation not before the burnout of "
      "motor[1] at 10.0 s (no hot staging)"));
  EXPECT_TRUE(Contains(
      Issues(ReplaceFirst(kStaged, "separation_delay_s = 1.0", "separation_time_s = 11.0\n"
                                                               "separation_delay_s = 1.0")),
      "staged.toml:21: upper_stage[1].separation_delay_s = 1.0: expected exactly one of separation_time_s (s) and "
      "separation_delay_s"));
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "separation_delay_s = 1.0\n", "")),
                       "staged.toml:19: upper_stage[1].separation_delay_s (missing): expected exactly one "
                       "of separation_time_s"));
  // Both, the second by --set: refused at validation too.
  EXPECT_TRUE(Contains(FormatIssues(IssuesOf([&] {
                         ValidateProblem(ParseProblem(kStaged, "staged.toml",
                                                      {"upper_stage[1].separation_time_s=12"}));
                       })),
                       "upper_stage[1].separation_delay_s = 1.0: expected exactly one of"));
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "separation_delay_s = 1.0", "separation_delay_s = -1")),
                       "upper_stage[1].separation_delay_s = -1: expected"));
  // The upper stage's structure must be lighter than the stack's.
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "mass_kg = 6.0", "mass_kg = 25.0")),
                       "upper_stage[1].vehicle.mass_kg = 25.0: expected less than the structure of "
                       "the stage below (20.0 kg): a separation drops mass"));
  // A delay after the burnout of a stage without a motor.
  const std::string no_booster = ReplaceFirst(
      kStaged, "[[motor]]\ntime_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n", "");
  EXPECT_TRUE(Contains(Issues(no_booster),
                       "upper_stage[1].separation_delay_s = 1.0: expected separation_time_s: stage "
                       "1 has no motor whose burnout the delay could follow"));
}

TEST(StagingInput, AnUpperStagesVehicleAndAeroGetTheProblemsChecks) {
  // Located in the file at the upper stage's own keys (lines 24 and 28).
  const std::string issues = Issues(ReplaceFirst(
      ReplaceFirst(kStaged, "inertia_y_kgm2 = 0.8", "inertia_y_kgm2 = -0.8"),
      "reference_area_m2 = 0.005", "reference_area_m2 = 0"));
  EXPECT_TRUE(Contains(issues, "staged.toml:24: upper_stage[1].vehicle.inertia_y_kgm2 = -0.8: expected > 0"));
  EXPECT_TRUE(Contains(issues, "staged.toml:28: upper_stage[1].aero.reference_area_m2 = 0.0: expected > 0 (m^2)"));
  // A required key of the upper stage's vehicle, an unknown key, a table of the wrong model.
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "mass_kg = 6.0\n", "")),
                       "staged.toml:21: upper_stage[1].vehicle.mass_kg (missing): expected a number (kg); required"));
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "mass_kg = 6.0", "mas_kg = 6.0")),
                       "upper_stage[1].vehicle.mas_kg"));
  EXPECT_TRUE(Contains(Issues(ReplaceFirst(kStaged, "model = \"nol\"", "model = \"constant\"")),
                       "upper_stage[1].aero.cx"));
}

TEST(StagingInput, SetReachesTheUpperStagesKeysAndTables) {
  ProblemSpec spec = ParseProblem(kStaged, "staged.toml");
  SetScalar(spec, "upper_stage[1].vehicle.mass_kg", 5.5);
  SetScalar(spec, "upper_stage[1].aero.cx.constant", -0.25);
  SetScalar(spec, "upper_stage[1].aero.cx.scale", 1.1);
  SetScalar(spec, "upper_stage[1].separation_delay_s", 2.0);
  EXPECT_EQ(GetScalar(spec, "upper_stage[1].vehicle.mass_kg"), 5.5);
  EXPECT_EQ(GetScalar(spec, "upper_stage[1].aero.cx.constant"), -0.25);
  EXPECT_EQ(GetScalar(spec, "upper_stage[1].aero.cx.scale"), 1.1);
  EXPECT_EQ(GetScalar(spec, "upper_stage[1].separation_delay_s"), 2.0);
  EXPECT_TRUE(IsRealScalarPath("upper_stage[1].aero.cx.scale"));
  EXPECT_TRUE(Contains(FormatIssues(IssuesOf([&] { SetScalar(spec, "upper_stage[2].vehicle.mass_kg", 1.0); })),
                       "upper_stage[2].vehicle.mass_kg = 1.0: expected a [[upper_stage]] of the "
                       "problem, which has 1 (numbered from 1)"));
  EXPECT_TRUE(Contains(FormatIssues(IssuesOf([&] { SetScalar(spec, "upper_stage[1].aero.cm.scale", 1.0); })),
                       "upper_stage[1].aero.cm.scale = 1.0: expected a table [aero.cm] in the problem to scale"));
  // --set on the command line, through the loader.
  const ProblemSpec set = ParseProblem(kStaged, "staged.toml", {"upper_stage[1].vehicle.mass_kg=5"});
  EXPECT_EQ(set.upper_stages[0].vehicle.mass_kg, 5.0);
}

TEST(StagingInput, TheResolvedCopyWritesTheStagesAndReadsTheSame) {
  const ProblemSpec spec = ParseProblem(kStaged, "staged.toml");
  const std::string resolved = FormatResolvedProblem(spec);
  EXPECT_TRUE(Contains(resolved, "[[upper_stage]]\nseparation_delay_s = 1"));
  EXPECT_TRUE(Contains(resolved, "[upper_stage.vehicle]\nmass_kg = 6"));
  EXPECT_TRUE(Contains(resolved, "[upper_stage.aero.cx]"));
  const ProblemSpec again = ParseProblem(resolved, "staged.toml");
  EXPECT_TRUE(DifferingKeys(spec, again).empty());
  ASSERT_EQ(again.upper_stages.size(), 1u);
  EXPECT_EQ(again.upper_stages[0].aero.tables.at("cx").constant, -0.3);
  EXPECT_EQ(again.motors[1].ignition_delay_s, 0.5);
  EXPECT_EQ(FormatResolvedProblem(again), resolved);
}

}  // namespace
}  // namespace sixdof
