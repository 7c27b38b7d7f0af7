// ValidateProblem: every physical check names the file, line, key path, value and expectation.

#include "sixdof/problem/validate_problem.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

using testing::Contains;

// A valid problem; line numbers matter.
constexpr const char* kValid =
    "[vehicle]\n"                 // 1
    "mass_kg = 14.59\n"           // 2
    "inertia_x_kgm2 = 1.0\n"      // 3
    "inertia_y_kgm2 = 2.0\n"      // 4
    "inertia_z_kgm2 = 2.0\n"      // 5
    "[aero]\n"                    // 6
    "reference_area_m2 = 0.01\n"  // 7
    "reference_length_m = 0.1\n"  // 8
    "[termination]\n"             // 9
    "time_s = 10\n";              // 10
constexpr int kNextLine = 11;     // the first line of text appended to kValid

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The issues ValidateProblem reports for a spec (empty if it passes).
std::vector<InputIssue> IssuesOf(const ProblemSpec& spec) {
  try {
    ValidateProblem(spec);
  } catch (const InputError& error) {
    return error.issues();
  }
  return {};
}

/// Issues of kValid with `from` replaced by `to` (from empty: `to` appended), plus overrides.
std::vector<InputIssue> IssuesOf(const std::string& from, const std::string& to,
                                 const std::vector<std::string>& overrides = {}) {
  const std::string text = from.empty() ? std::string(kValid) + to : Replace(kValid, from, to);
  return IssuesOf(ParseProblem(text, "case.toml", overrides));
}

/// The message of the one issue; a test failure unless there is exactly one.
std::string OnlyMessage(const std::string& from, const std::string& to,
                        const std::vector<std::string>& overrides = {}) {
  const std::vector<InputIssue> issues = IssuesOf(from, to, overrides);
  EXPECT_EQ(issues.size(), 1u);
  if (issues.size() != 1) {
    for (const InputIssue& issue : issues) ADD_FAILURE() << issue.Format();
  }
  return issues.empty() ? "" : issues.front().Format();
}

std::string At(int line) { return "case.toml:" + std::to_string(line) + ": "; }

TEST(ValidateProblem, ValidProblemPasses) {
  EXPECT_NO_THROW(ValidateProblem(ParseProblem(kValid, "case.toml")));
}

// --- finite ------------------------------------------------------------------------------

TEST(ValidateProblem, NanOrInfinityAnywhere) {
  // Reported once, as not finite (not also as "> 0").
  EXPECT_EQ(OnlyMessage("mass_kg = 14.59", "mass_kg = nan"),
            At(2) + "vehicle.mass_kg = nan: expected a finite number");
  EXPECT_EQ(OnlyMessage("", "[earth]\nj2 = -inf\n"),
            At(kNextLine + 1) + "earth.j2 = -inf: expected a finite number");
  EXPECT_EQ(OnlyMessage("", "", {"termination.altitude_m=inf"}),
            "--set termination.altitude_m = inf: expected a finite number");
  EXPECT_EQ(OnlyMessage("",
                        "[wind]\nmodel = \"table\"\naltitude_m = [0, nan]\n"
                        "north_mps_table = [1, 2]\neast_mps_table = [0, 0]\n"),
            At(kNextLine + 2) +
                "wind.altitude_m = [0.0, nan]: expected finite numbers; element 1 is nan");
}

// --- vehicle -----------------------------------------------------------------------------

TEST(ValidateProblem, MassAndInertiasPositive) {
  EXPECT_EQ(OnlyMessage("mass_kg = 14.59", "mass_kg = -1"),
            At(2) + "vehicle.mass_kg = -1.0: expected > 0 (kg)");
  // The triangle inequality is not checked on top of it.
  EXPECT_EQ(OnlyMessage("inertia_y_kgm2 = 2.0", "inertia_y_kgm2 = 0"),
            At(4) + "vehicle.inertia_y_kgm2 = 0.0: expected > 0 (kg m^2)");
}

TEST(ValidateProblem, TriangleInequalityOfPrincipalInertias) {
  EXPECT_EQ(OnlyMessage("inertia_x_kgm2 = 1.0", "inertia_x_kgm2 = 4.5"),
            At(3) +
                "vehicle.inertia_x_kgm2 = 4.5: expected <= inertia_y_kgm2 + inertia_z_kgm2 = 4.0 "
                "(triangle inequality of principal moments of inertia)");
  // Equality is a flat body: allowed.
  EXPECT_TRUE(IssuesOf("inertia_x_kgm2 = 1.0", "inertia_x_kgm2 = 4.0").empty());
  EXPECT_EQ(OnlyMessage("inertia_z_kgm2 = 2.0", "inertia_z_kgm2 = 3.5"),
            At(5) +
                "vehicle.inertia_z_kgm2 = 3.5: expected <= inertia_x_kgm2 + inertia_y_kgm2 = 3.0 "
                "(triangle inequality of principal moments of inertia)");
}

TEST(ValidateProblem, NonrollingFrameNeedsEqualTransverseInertias) {
  const std::string nonrolling = "[dynamics]\nbody_axes = \"nonrolling\"\n";
  EXPECT_TRUE(IssuesOf("", nonrolling).empty());
  const std::string message = OnlyMessage("", nonrolling, {"vehicle.inertia_z_kgm2=2.5"});
  EXPECT_EQ(message, At(kNextLine + 1) +
                         "dynamics.body_axes = \"nonrolling\": expected \"rolling\": "
                         "vehicle.inertia_y_kgm2 = 2.0 != vehicle.inertia_z_kgm2 = 2.5, and if "
                         "I_y != I_z the rolling frame must be used");
}

// --- aero --------------------------------------------------------------------------------

TEST(ValidateProblem, ReferenceAreaAndLengths) {
  EXPECT_EQ(OnlyMessage("reference_area_m2 = 0.01", "reference_area_m2 = 0"),
            At(7) + "aero.reference_area_m2 = 0.0: expected > 0 (m^2)");
  EXPECT_EQ(OnlyMessage("reference_length_m = 0.1", "reference_length_m = -0.1"),
            At(8) +
                "aero.reference_length_m = -0.1: expected > 0 (m), or 0 when no moment "
                "coefficient uses it");
  EXPECT_TRUE(IssuesOf("reference_length_m = 0.1", "reference_length_m = 0").empty());
  EXPECT_EQ(OnlyMessage("reference_length_m = 0.1",
                        "reference_length_m = 0\nroll_damping_per_rad = -0.1"),
            At(8) +
                "aero.reference_length_m = 0.0: expected > 0 (m): a non-zero moment "
                "coefficient uses it (its axis has no reference length of its own)");
  EXPECT_EQ(OnlyMessage("reference_length_m = 0.1",
                        "reference_length_m = 0.1\nyaw_reference_length_m = 0"),
            At(9) + "aero.yaw_reference_length_m = 0.0: expected > 0 (m)");
  EXPECT_EQ(
      OnlyMessage("reference_length_m = 0.1", "reference_length_m = 0.1\nminimum_airspeed_mps = 0"),
      At(9) + "aero.minimum_airspeed_mps = 0.0: expected > 0 (m/s)");
}

// --- integrator, times, output -----------------------------------------------------------

TEST(ValidateProblem, IntegratorSettings) {
  EXPECT_EQ(OnlyMessage("", "[integrator]\nrelative_tolerance = 0\n"),
            At(kNextLine + 1) + "integrator.relative_tolerance = 0.0: expected > 0");
  EXPECT_EQ(OnlyMessage("", "[integrator]\nabsolute_tolerance = -1e-9\n"),
            At(kNextLine + 1) + "integrator.absolute_tolerance = -1e-09: expected > 0");
  EXPECT_EQ(OnlyMessage("", "[integrator]\nmax_step_s = 0.1\nmin_step_s = 0.1\n"),
            At(kNextLine + 2) +
                "integrator.min_step_s = 0.1: expected < integrator.max_step_s "
                "= 0.1 (s)");
  EXPECT_TRUE(IssuesOf("", "[integrator]\nmax_step_s = 0\nmin_step_s = 0.1\n").empty());
  EXPECT_EQ(OnlyMessage("", "[integrator]\nmethod = \"rk4\"\nstep_s = 0\n"),
            At(kNextLine + 2) +
                "integrator.step_s = 0.0: expected > 0 (s) for "
                "integrator.method = \"rk4\"");
  EXPECT_TRUE(IssuesOf("", "[integrator]\nstep_s = 0\n").empty());  // dopri5 ignores it
  EXPECT_EQ(OnlyMessage("", "[integrator]\nmax_steps = 0\n"),
            At(kNextLine + 1) + "integrator.max_steps = 0: expected > 0");
  EXPECT_EQ(OnlyMessage("", "[integrator]\ninitial_step_s = -1\n"),
            At(kNextLine + 1) + "integrator.initial_step_s = -1.0: expected >= 0 (s)");
}

TEST(ValidateProblem, FinalTimeAfterInitialTime) {
  EXPECT_EQ(OnlyMessage("", "[initial]\ntime_s = 10\n"),
            At(10) + "termination.time_s = 10.0: expected > initial.time_s = 10.0 (s)");
}

TEST(ValidateProblem, OutputSampling) {
  EXPECT_EQ(OnlyMessage("", "[output]\nevery_s = 0\n"),
            At(kNextLine + 1) +
                "output.every_s = 0.0: expected > 0 (s), or output.every_steps "
                "> 0: one of them must select the samples");
  EXPECT_TRUE(IssuesOf("", "[output]\nevery_s = 0\nevery_steps = 10\n").empty());
  EXPECT_EQ(OnlyMessage("", "[output]\nevery_s = -0.1\n"),
            At(kNextLine + 1) + "output.every_s = -0.1: expected >= 0 (s)");
  EXPECT_EQ(OnlyMessage("", "[output]\nevery_steps = -2\n"),
            At(kNextLine + 1) + "output.every_steps = -2: expected >= 0");
}

// --- wind --------------------------------------------------------------------------------

TEST(ValidateProblem, ConstantWindIsExactlyOnePair) {
  EXPECT_TRUE(IssuesOf("", "[wind]\nmodel = \"constant\"\nspeed_mps = 5\nfrom_azimuth_deg = 270\n")
                  .empty());
  EXPECT_TRUE(IssuesOf("", "[wind]\nmodel = \"constant\"\nnorth_mps = 5\neast_mps = 0\n").empty());
  EXPECT_EQ(OnlyMessage("", "[wind]\nmodel = \"constant\"\n"),
            At(kNextLine + 1) +
                "wind.model = \"constant\": expected exactly one of "
                "wind.speed_mps + wind.from_azimuth_deg or wind.north_mps + "
                "wind.east_mps for wind.model = \"constant\"");
  EXPECT_EQ(OnlyMessage("", "[wind]\nmodel = \"constant\"\nspeed_mps = 5\n"),
            At(kNextLine) +
                "wind.from_azimuth_deg (missing): expected a number together with "
                "wind.speed_mps: exactly one of wind.speed_mps + "
                "wind.from_azimuth_deg or wind.north_mps + wind.east_mps for "
                "wind.model = \"constant\"");
  EXPECT_TRUE(Contains(OnlyMessage("",
                                   "[wind]\nmodel = \"constant\"\nspeed_mps = 5\n"
                                   "from_azimuth_deg = 0\nnorth_mps = 1\neast_mps = 1\n"),
                       At(kNextLine + 4) + "wind.north_mps = 1.0: expected no north/east "
                                           "component together with speed_mps"));
  EXPECT_EQ(OnlyMessage("",
                        "[wind]\nmodel = \"constant\"\nspeed_mps = -5\n"
                        "from_azimuth_deg = 0\n"),
            At(kNextLine + 2) + "wind.speed_mps = -5.0: expected >= 0 (m/s)");
}

TEST(ValidateProblem, WindTable) {
  const std::string table = "[wind]\nmodel = \"table\"\n";
  EXPECT_TRUE(IssuesOf("", table + "altitude_m = [0, 1000]\nnorth_mps_table = [1, 2]\n"
                                   "east_mps_table = [0, 0]\n")
                  .empty());
  EXPECT_EQ(OnlyMessage("", table + "altitude_m = [0]\nnorth_mps_table = [1]\n"
                                    "east_mps_table = [0]\n"),
            At(kNextLine + 2) +
                "wind.altitude_m = [0.0]: expected at least 2 breakpoints for "
                "wind.model = \"table\"");
  EXPECT_EQ(OnlyMessage("", table + "altitude_m = [0, 100, 100, 50]\n"
                                    "north_mps_table = [1, 2, 3, 4]\n"
                                    "east_mps_table = [0, 0, 0, 0]\n"),
            At(kNextLine + 2) +
                "wind.altitude_m = [0.0, 100.0, 100.0, 50.0]: expected strictly "
                "increasing breakpoints; element 2 (100.0) is not greater than "
                "element 1 (100.0)");
  EXPECT_TRUE(Contains(OnlyMessage("", table + "altitude_m = [0, 1000]\n"),
                       At(kNextLine + 1) + "wind.model = \"table\": expected exactly one of "
                                           "wind.speed_mps_table + wind.from_azimuth_deg_table"));
  EXPECT_TRUE(Contains(OnlyMessage("", table + "altitude_m = [0, 1000]\n"
                                               "speed_mps_table = [1, 2]\n"
                                               "from_azimuth_deg_table = [0, 0]\n"
                                               "east_mps_table = [0, 0]\n"),
                       At(kNextLine + 5) + "wind.east_mps_table = [0.0, 0.0]: expected no "
                                           "north/east table together with"));
  EXPECT_TRUE(Contains(OnlyMessage("", table + "altitude_m = [0, 1000]\n"
                                               "speed_mps_table = [1, 2, 3]\n"
                                               "from_azimuth_deg_table = [0, 0]\n"),
                       At(kNextLine + 3) + "wind.speed_mps_table = [1.0, 2.0, 3.0]: expected 2 "
                                           "values, one per wind.altitude_m breakpoint"));
  EXPECT_TRUE(Contains(OnlyMessage("", table + "altitude_m = [0, 1000]\n"
                                               "north_mps_table = [1, 2]\n"),
                       At(kNextLine) + "wind.east_mps_table = []: expected 2 values"));
  EXPECT_TRUE(Contains(OnlyMessage("", table + "altitude_m = [0, 1000]\n"
                                               "speed_mps_table = [1, -2]\n"
                                               "from_azimuth_deg_table = [0, 0]\n"),
                       "wind.speed_mps_table = [1.0, -2.0]: expected values >= 0 (m/s); "
                       "element 1 is -2.0"));
}

// --- earth, initial state, dynamics ------------------------------------------------------

TEST(ValidateProblem, EarthConstants) {
  EXPECT_EQ(OnlyMessage("", "[earth]\nradius_m = 0\n"),
            At(kNextLine + 1) + "earth.radius_m = 0.0: expected > 0 (m)");
  EXPECT_EQ(OnlyMessage("", "[earth]\nsemi_major_axis_m = -1\n"),
            At(kNextLine + 1) + "earth.semi_major_axis_m = -1.0: expected > 0 (m)");
  EXPECT_EQ(OnlyMessage("", "[earth]\ngm_m3ps2 = 0\n"),
            At(kNextLine + 1) + "earth.gm_m3ps2 = 0.0: expected > 0 (m^3/s^2)");
  EXPECT_EQ(OnlyMessage("", "[earth]\nflattening = 1\n"),
            At(kNextLine + 1) + "earth.flattening = 1.0: expected 0 <= flattening < 1");
  EXPECT_EQ(OnlyMessage("", "[earth]\nflattening = -0.01\n"),
            At(kNextLine + 1) + "earth.flattening = -0.01: expected 0 <= flattening < 1");
  EXPECT_TRUE(IssuesOf("", "[earth]\nflattening = 0\n").empty());
  EXPECT_EQ(OnlyMessage("", "[earth]\nmodel = \"sphere\"\nsurface_gravity_mps2 = 0\n"),
            At(kNextLine + 2) + "earth.surface_gravity_mps2 = 0.0: expected > 0 (m/s^2)");
}

TEST(ValidateProblem, ConstantAtmosphere) {
  EXPECT_EQ(OnlyMessage("", "[atmosphere]\nmodel = \"constant\"\ntemperature_k = 0\n"),
            At(kNextLine + 2) + "atmosphere.temperature_k = 0.0: expected > 0 (K)");
  EXPECT_TRUE(IssuesOf("", "[atmosphere]\nmodel = \"constant\"\ndensity_kgpm3 = 0\n").empty());
}

TEST(ValidateProblem, InitialLatitudeAndAltitude) {
  EXPECT_EQ(OnlyMessage("", "[initial]\nlatitude_deg = -90.5\n"),
            At(kNextLine + 1) +
                "initial.latitude_deg = -90.5: expected a latitude in [-90, 90] "
                "(deg)");
  EXPECT_TRUE(IssuesOf("", "[initial]\nlatitude_deg = 90\n").empty());
  EXPECT_EQ(OnlyMessage("", "[initial]\naltitude_m = -5000\n"),
            At(kNextLine + 1) + "initial.altitude_m = -5000.0: expected > -5000 (m)");
}

TEST(ValidateProblem, OrthogonalityIterations) {
  EXPECT_EQ(OnlyMessage("", "[dynamics]\northogonality_iterations = -1\n"),
            At(kNextLine + 1) + "dynamics.orthogonality_iterations = -1: expected >= 0");
}

// --- sources of values -------------------------------------------------------------------

TEST(ValidateProblem, ValueFromSetIsReportedAsTheFlag) {
  EXPECT_EQ(OnlyMessage("", "", {"vehicle.mass_kg=0"}),
            "--set vehicle.mass_kg = 0.0: expected > 0 (kg)");
}

TEST(ValidateProblem, DefaultValueIsLocatedAtItsSection) {
  // earth.radius_m is not in the file: the [earth] line locates it.
  ProblemSpec spec = ParseProblem(std::string(kValid) + "[earth]\nmodel = \"sphere\"\n", "c.toml");
  SetScalar(spec, "earth.radius_m", -1.0);
  const std::vector<InputIssue> issues = IssuesOf(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].Format(), "c.toml:11: earth.radius_m = -1.0: expected > 0 (m)");
}

TEST(ValidateProblem, SpecBuiltInCode) {
  ProblemSpec spec;  // no source: no file, no lines
  spec.vehicle = {1.0, 1.0, 1.0, 1.0};
  spec.aero.reference_area_m2 = 1.0;
  spec.termination.time_s = 1.0;
  EXPECT_TRUE(IssuesOf(spec).empty());
  spec.earth.model = "flat";
  const std::vector<InputIssue> issues = IssuesOf(spec);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].Format(), "earth.model = \"flat\": expected one of \"wgs84\", \"sphere\"");
}

TEST(ValidateProblem, EveryIssueIsReportedAtOnce) {
  std::string text = Replace(kValid, "mass_kg = 14.59", "mass_kg = 0");
  text = Replace(text, "reference_area_m2 = 0.01", "reference_area_m2 = -1");
  text += "[initial]\nlatitude_deg = 100\n[output]\nevery_s = -1\n";
  try {
    ValidateProblem(ParseProblem(text, "case.toml"));
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    ASSERT_EQ(error.issues().size(), 4u);
    const std::string message = error.what();
    EXPECT_TRUE(Contains(message, At(2) + "vehicle.mass_kg = 0.0: expected > 0 (kg)\n"));
    EXPECT_TRUE(Contains(message, At(7) + "aero.reference_area_m2 = -1.0: expected > 0 (m^2)"));
    EXPECT_TRUE(Contains(message, At(12) + "initial.latitude_deg = 100.0"));
    EXPECT_TRUE(Contains(message, At(14) + "output.every_s = -1.0: expected >= 0 (s)"));
  }
}

}  // namespace
}  // namespace sixdof
