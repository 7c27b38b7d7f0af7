// The optimization file through the input machinery: the resolved copy of every shipped
// optimization reads back as the same spec (the base problem inline), an inline [base] keeps
// its lines, and unknown keys are found at every depth.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sixdof/core/error.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/optimization_schema.h"
#include "sixdof/problem/problem_schema.h"
#include "support/input_messages.h"
#include "support/reference.h"

namespace sixdof {
namespace {

using testing::JoinItems;

std::string Messages(const std::string& text, const std::vector<std::string>& set = {}) {
  return testing::FormatIssues(
      testing::IssuesOf([&] { ParseOptimization(text, "dir/opt.toml", set); }));
}

class ShippedOptimization : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedOptimization, ResolvedCopyIsSelfContainedAndReadsBackTheSameSpec) {
  const std::filesystem::path file =
      testing::SourceDir() / "problems/optimize" / GetParam() / "optimize.toml";
  const OptimizationSpec spec = LoadOptimization(file, {"termination.time_s=0.75"});
  const std::string text = FormatResolvedOptimization(spec);
  EXPECT_EQ(text.find("\nproblem ="), std::string::npos) << text;  // the base is inline
  EXPECT_NE(text.find("\n[base.vehicle]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n[base.termination]\ntime_s = 0.75"), std::string::npos) << text;
  // Read from elsewhere: it needs no other file.
  const OptimizationSpec again = ParseOptimization(text, "/nowhere/resolved.toml");
  EXPECT_EQ(JoinItems(DifferingPaths(OptimizationSchema(), &spec, &again)), "");
  EXPECT_EQ(JoinItems(DifferingPaths(ProblemSchema(), &spec.base, &again.base)), "");
  EXPECT_EQ(again.base_source, "/nowhere/resolved.toml [base]");
  // The same text again, but for the comment naming where it was read from.
  const auto without_header = [](const std::string& s) { return s.substr(s.find("\n\n")); };
  EXPECT_EQ(without_header(FormatResolvedOptimization(again)), without_header(text));
  // The comparison would see a changed bound, option or base key.
  OptimizationSpec other = again;
  other.variables.back().upper += 1.0;
  other.base.vehicle.mass_kg *= 2.0;
  EXPECT_EQ(JoinItems(DifferingPaths(OptimizationSchema(), &spec, &other)),
            "variables[" + std::to_string(spec.variables.size()) + "].upper base.vehicle.mass_kg ");
}

INSTANTIATE_TEST_SUITE_P(All, ShippedOptimization,
                         ::testing::Values("finner_resonance", "finner_range", "finner_global"));

// Line numbers matter: the tests check them.
constexpr const char* kInline =
    "[optimization]\n"                        // 1
    "name = \"t\"\n"                          // 2
    "[base.vehicle]\n"                        // 3
    "mass_kg = 14.59\n"                       // 4
    "inertia_x_kgm2 = 4.88\n"                 // 5
    "inertia_y_kgm2 = 4.88\n"                 // 6
    "inertia_z_kgm2 = 4.88\n"                 // 7
    "[base.aero]\n"                           // 8
    "reference_area_m2 = 0.0182\n"            // 9
    "drag_coefficient = 0.1\n"                // 10
    "[base.initial]\n"                        // 11
    "altitude_m = 1000.0\n"                   // 12
    "velocity_east_mps = 100.0\n"             // 13
    "[base.termination]\n"                    // 14
    "time_s = 1.0\n"                          // 15
    "[[variables]]\n"                         // 16
    "path = \"initial.velocity_east_mps\"\n"  // 17
    "lower = 50.0\n"                          // 18
    "upper = 150.0\n"                         // 19
    "[[objective]]\n"                         // 20
    "metric = \"range_m\"\n"                  // 21
    "[[constraints]]\n"                       // 22
    "metric = \"peak_total_aoa_deg\"\n"       // 23
    "upper = 5.0\n";                          // 24

std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  return testing::ReplaceFirst(text, from, to);
}

TEST(InlineBase, IssuesKeepTheLinesOfTheFileAndNameTheKeysAsWritten) {
  std::string text = Replace(kInline, "drag_coefficient = 0.1", "drag_coeficient = 0.1");
  text = Replace(text, "altitude_m = 1000.0", "altitude_m = \"high\"");
  EXPECT_EQ(Messages(text),
            "dir/opt.toml:10: base.aero.drag_coeficient = 0.1: expected one of: model, "
            "fin_cant_deg, cxdelta2_per_rad2, asymmetry_a_deg, asymmetry_b_deg, roll_symmetry_deg, "
            "force_free_above_m, moment_reference_station_m, reference_area_m2, reference_length_m, "
            "roll_reference_length_m, pitch_reference_length_m, yaw_reference_length_m, "
            "drag_coefficient, axial_force_coefficient, normal_force_slope_per_rad, "
            "pitching_moment_slope_per_rad, roll_moment_coefficient, pitching_moment_coefficient, "
            "roll_damping_per_rad, pitch_damping_per_rad, yaw_damping_per_rad, damping_rates, "
            "minimum_airspeed_mps, "
            "[base.aero.cx], [base.aero.cxp], [base.aero.cy], [base.aero.cz], [base.aero.cl], "
            "[base.aero.cldelta], [base.aero.clp], [base.aero.cm], [base.aero.cn], "
            "[base.aero.cmq], [base.aero.cnp], [base.aero.cmdeltaa]; did you mean "
            "base.aero.drag_coefficient?\n"
            "dir/opt.toml:12: base.initial.altitude_m = \"high\": expected a number (m)\n");
  // Validation of the base problem: the same lines and names.
  EXPECT_EQ(Messages(Replace(kInline, "inertia_x_kgm2 = 4.88", "inertia_x_kgm2 = -4.88")),
            "dir/opt.toml:5: base.vehicle.inertia_x_kgm2 = -4.88: expected > 0 (kg m^2)\n");
  // A required key missing from the base: at its section's line.
  EXPECT_EQ(Messages(Replace(kInline, "time_s = 1.0\n", "")),
            "dir/opt.toml:14: base.termination.time_s (missing): expected a number (s); "
            "required\n");
  // A table section of the base problem, with its own keys.
  EXPECT_EQ(Messages(std::string(kInline) + "[base.aero.cx]\nvalues = [1, 2]\nmach = [0, 1, 2]\n"),
            "dir/opt.toml:25: base.aero.cx = 2 values: expected 3 values, one per breakpoint\n");
}

TEST(InlineBase, SetEntriesApplyToTheBaseAndAreNamedAsSet) {
  const OptimizationSpec spec = ParseOptimization(kInline, "dir/opt.toml", {"vehicle.mass_kg=2"});
  EXPECT_EQ(spec.base.vehicle.mass_kg, 2.0);
  EXPECT_EQ(Messages(kInline, {"vehicle.mass_kg=-2"}),
            "--set vehicle.mass_kg = -2.0: expected > 0 (kg)\n");
  EXPECT_EQ(Messages(kInline, {"vehicle.mas_kg=2"}),
            "--set vehicle.mas_kg = 2: expected one of: mass_kg, inertia_x_kgm2, "
            "inertia_y_kgm2, inertia_z_kgm2, cg_station_m, aft_station_m, nose_station_m; did you "
            "mean vehicle.mass_kg?\n");
}

TEST(OptimizationFile, UnknownKeysInArrayItemsAndSolverOptions) {
  EXPECT_EQ(Messages(Replace(kInline, "upper = 5.0", "uper = 5.0")),
            "dir/opt.toml:22: constraints[1].upper (missing): expected at least one of lower, "
            "upper, equals\n"
            "dir/opt.toml:24: constraints[1].uper = 5.0: expected one of: metric, start_time_s, "
            "end_time_s, min_altitude_m, max_altitude_m, smoothing, smoothing_width, p, lower, "
            "upper, equals, scale, statistic, level, k, statistic_width, above, probability; did you "
            "mean constraints[1].upper?\n");
  // A single [objective] table is an objective too.
  EXPECT_EQ(ParseOptimization(Replace(kInline, "[[objective]]", "[objective]"), "dir/opt.toml")
                .objective.size(),
            1u);
  EXPECT_EQ(
      Messages(std::string(kInline) + "[solver]\nmultistart = 0\n[solver.options]\nmu = [1]\n"),
      "dir/opt.toml:26: solver.multistart = 0: expected an integer >= 1\n"
      "dir/opt.toml:28: solver.options.mu = [1]: expected a number, an integer, a string "
      "or true/false\n");
}

}  // namespace
}  // namespace sixdof
