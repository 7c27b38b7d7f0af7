// Staging (issue #13 item 4) against closed forms: the two-stage rocket equation in vacuum,
// the jump of the state to the upper stage's centre of mass at the separation (position and
// the rigid body's velocity), the timeline of separations and ignitions, the stage column and
// the per-stage mass properties; and the derivatives of the flight with respect to the
// separation delay, the upper motor's ignition delay and the upper stage's dry mass (one Jet
// run across the separation's reset and its saltation) against central differences.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"
#include "sixdof/vehicle/staging.h"
#include "support/problem_derivatives.h"

namespace sixdof {
namespace {

// Stage 1: 20 kg of structure (CG at station 1.0) with a booster of 1000 N for 10 s burning
// 5 kg at station 0.5, and the upper stage's motor of 500 N for 8 s burning 2 kg at station
// 2.5 (both v_e = 2000 m/s). Separation 1 s after the booster's burnout; the upper stage, 6 kg
// of structure with its CG at station 3.0, ignites 0.5 s later. No gravity, no aerodynamic
// loads: a straight line along the body axis.
constexpr double kVe = 2000.0, kF1 = 1000.0, kF2 = 500.0, kB1 = 10.0, kB2 = 8.0;
constexpr double kDry1 = 20.0, kDry2 = 6.0, kMp1 = 5.0, kMp2 = 2.0;
constexpr double kSeparation = kB1 + 1.0, kIgnition2 = kSeparation + 0.5;

std::string Problem(const std::string& initial_rates = "", double end_s = 25.0) {
  return "[earth]\ngravity = \"none\"\nrotation = false\n[atmosphere]\nmodel = \"constant\"\n"
         "[vehicle]\nmass_kg = 20.0\ncg_station_m = 1.0\ninertia_x_kgm2 = 0.05\n"
         "inertia_y_kgm2 = 4.0\ninertia_z_kgm2 = 4.0\n"
         "[aero]\nmodel = \"constant\"\nreference_area_m2 = 0.01\n"
         "[[motor]]\ntime_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n"
         "nozzle_station_m = 0.0\npropellant_station_m = 0.5\n"
         "[[motor]]\nstage = 2\nignition_delay_s = 0.5\ntime_s = [0, 8]\nthrust_n = [500, 500]\n"
         "propellant_mass_kg = 2\nnozzle_station_m = 2.0\npropellant_station_m = 2.5\n"
         "[[upper_stage]]\nseparation_delay_s = 1.0\n"
         "[upper_stage.vehicle]\nmass_kg = 6.0\ncg_station_m = 3.0\ninertia_x_kgm2 = 0.01\n"
         "inertia_y_kgm2 = 0.8\ninertia_z_kgm2 = 0.8\n"
         "[upper_stage.aero]\nmodel = \"constant\"\nreference_area_m2 = 0.005\n"
         "[initial]\nvelocity_north_mps = 0.0\n" + initial_rates +
         "[integrator]\nmethod = \"dop853\"\nrelative_tolerance = 1e-13\nabsolute_tolerance = 1e-13\n"
         "[output]\nevery_s = 0.25\n[termination]\ntime_s = " + std::to_string(end_s) + "\n";
}

ProblemSpec Spec(const std::string& text) {
  ProblemSpec spec = ParseProblem(text, "staged.toml");
  ValidateProblem(spec);
  return spec;
}

const EventRecord<double>* FindEvent(const SimulationResult<double>& r, const std::string& name) {
  for (const EventRecord<double>& e : r.events) if (e.name == name) return &e;
  ADD_FAILURE() << "no event " << name;
  return nullptr;
}

/// Distance of a rocket from rest over t of a burn of mass flow mdot from mass m0.
double BurnDistance(double m0, double mdot, double t) {
  return kVe * (t + (m0 / mdot - t) * std::log(1.0 - mdot * t / m0));
}

// The separation times, the upper motor's ignition and the per-stage propulsion follow the
// timeline: separation = burnout + delay, ignition = separation + ignition_delay_s.
TEST(Staging, TimelineOfSeparationAndUpperIgnition) {
  const Scenario<double> s = BuildScenario<double>(Spec(Problem()));
  ASSERT_EQ(s.model.separation_times_s.size(), 1u);
  EXPECT_DOUBLE_EQ(s.model.separation_times_s[0], kSeparation);
  ASSERT_EQ(s.model.propulsion.motors.size(), 2u);  // the stack carries both motors
  EXPECT_DOUBLE_EQ(s.model.propulsion.motors[1].ignition_time_s, kIgnition2);
  ASSERT_EQ(s.model.upper_stages.size(), 1u);
  const Model<double>& upper = s.model.Stage(1);
  ASSERT_EQ(upper.propulsion.motors.size(), 1u);  // the booster stays with stage 1
  EXPECT_DOUBLE_EQ(upper.propulsion.dry_mass_kg, kDry2);
  EXPECT_DOUBLE_EQ(upper.propulsion.motors[0].ignition_time_s, kIgnition2);
  EXPECT_FALSE(upper.launcher.present());
  // A given separation time instead, and the ScheduleStages rule without motors.
  std::vector<Motor<double>> none;
  const StageTimeline<double> t = ScheduleStages<double>({{5.0, 0.0}}, {}, {}, &none);
  EXPECT_EQ(t.separation_times_s, std::vector<double>{5.0});
  EXPECT_EQ(ScheduleStages<double>({{std::nullopt, 1.0}}, {}, {}, &none).stage_without_motor, 1);
}

// Two-stage Tsiolkovsky: dv = v_e ln(m0/m1) + v_e ln(m2/m3), and the distance: each burn's
// closed form, the coasts, and the jump of the state from the stack's CG to the upper stage's
// at the separation (dx = x_cg,upper - x_cg,stack along the body axis).
TEST(Staging, TwoStageRocketEquationAndTheJumpToTheUpperStagesCg) {
  const Scenario<double> s = BuildScenario<double>(Spec(Problem()));
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok()) << r.message;
  const double m0 = kDry1 + kMp1 + kMp2, m1 = kDry1 + kMp2, m2 = kDry2 + kMp2;
  const double v1 = kVe * std::log(m0 / m1), dv = v1 + kVe * std::log(m2 / kDry2);
  const double speed = VelocityI(r.samples.back().state).norm();
  std::printf("[ staging ] two-stage dv %.12g, simulated %.1e relative off\n", dv, speed / dv - 1.0);
  EXPECT_NEAR(speed, dv, 1e-9 * dv);  // as the single stage's Tsiolkovsky bound
  const double stack_cg = (kDry1 * 1.0 + kMp2 * 2.5) / m1, upper_cg = (kDry2 * 3.0 + kMp2 * 2.5) / m2;
  const double jump = upper_cg - stack_cg;
  const double t_end = r.samples.back().time_s;
  const double distance = BurnDistance(m0, kF1 / kVe, kB1) + v1 * (kSeparation - kB1) + jump +
                          v1 * (kIgnition2 - kSeparation) + v1 * kB2 +
                          BurnDistance(m2, kF2 / kVe, kB2) + dv * (t_end - kIgnition2 - kB2);
  const Vec3<double> p0 = PositionI(r.samples.front().state);
  const double flown = (PositionI(r.samples.back().state) - p0).norm();
  std::printf("[ staging ] distance %.9g m (CG jump %.6f m), simulated %.1e m off\n", distance,
              jump, flown - distance);
  EXPECT_NEAR(flown, distance, 1e-9 * distance);
  const EventRecord<double>* separation = FindEvent(r, "separation_1");
  ASSERT_NE(separation, nullptr);
  EXPECT_NEAR(separation->time_s, kSeparation, 1e-12);
  EXPECT_EQ(separation->stage, 0);  // recorded with the stage flying before it
  const EventRecord<double>* ignition = FindEvent(r, "ignition_2");
  ASSERT_NE(ignition, nullptr);
  EXPECT_EQ(ignition->stage, 1);
}

// The stage column and the mass columns: the stack's mass until the separation, then the
// upper stage's; the sample at the separation itself belongs to the stack.
TEST(Staging, StageAndMassColumnsSwitchAtTheSeparation) {
  const Scenario<double> s = BuildScenario<double>(Spec(Problem()));
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::vector<OutputRow<double>> rows = CalcOutputRows(s.model, r);
  int switches = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double t = rows[i][kColTime];
    const double stage = t <= kSeparation + 1e-9 ? 1.0 : 2.0;
    EXPECT_EQ(rows[i][kColStage], stage) << "t = " << t;
    if (i > 0 && rows[i][kColStage] != rows[i - 1][kColStage]) ++switches;
    const double mass = t <= kB1 ? kDry1 + kMp2 + kMp1 * (1.0 - t / kB1)
                        : stage == 1.0 ? kDry1 + kMp2
                        : t <= kIgnition2 ? kDry2 + kMp2
                                          : kDry2 + kMp2 * (1.0 - std::min(t - kIgnition2, kB2) / kB2);
    EXPECT_NEAR(rows[i][kColMass], mass, 1e-12 * mass) << "t = " << t;
  }
  EXPECT_EQ(switches, 1);
}

// A body turning at q when it separates: the new CG moves with the rigid body, v += w x r.
TEST(Staging, TheUpperStagesCgKeepsTheRigidBodysVelocity) {
  const double q = 0.2;  // rad/s, pitching
  const Scenario<double> s = BuildScenario<double>(
      Spec(Problem("q_radps = " + std::to_string(q) + "\n", kSeparation + 1e-3)));
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok()) << r.message;
  const EventRecord<double>* separation = FindEvent(r, "separation_1");
  ASSERT_NE(separation, nullptr);
  const StateVector<double>& before = separation->state;
  const StateVector<double>& after = r.samples.back().state;  // 1 ms later, coasting
  const double m1 = kDry1 + kMp2, m2 = kDry2 + kMp2;
  const double jump = (kDry2 * 3.0 + kMp2 * 2.5) / m2 - (kDry1 * 1.0 + kMp2 * 2.5) / m1;
  const Mat3<double> R = AttitudeR_IB(before);
  const Vec3<double> w = RatesB(before), r_B(jump, 0.0, 0.0);
  const Vec3<double> expected_v = VelocityI(before) + R * w.cross(r_B);
  const double dt = r.samples.back().time_s - separation->time_s;
  // No forces: the new CG coasts at its rigid-body velocity from the shifted point.
  const Vec3<double> expected_p = PositionI(before) + R * r_B + expected_v * dt;
  EXPECT_LT((VelocityI(after) - expected_v).norm(), 1e-9 * expected_v.norm());
  EXPECT_LT((PositionI(after) - expected_p).norm(), 1e-6);  // |p_I| ~ 6.4e6 m: ulps of 1e-9
  // q * jump (q less the boost's jet damping): the rate term matters here.
  EXPECT_GT((R * w.cross(r_B)).norm(), 0.1);
}

/// Final downrange distance along the flight (north displacement).
template <typename T>
T Distance(const ProblemSpec& spec, const ParameterSeeds<T>& seeds = {}) {
  const Scenario<T> s = BuildScenario<T>(spec, seeds);
  const SimulationResult<T> r = Simulate(s);
  EXPECT_TRUE(r.ok()) << r.message;
  return (PositionI(r.samples.back().state) - PositionI(r.samples.front().state)).norm();
}

// d distance / d (separation delay, upper ignition delay, upper dry mass): through the
// separation time (a time event whose reset map moves the state), the upper motor's ignition
// and the upper stage's mass flow, against central differences of double runs.
TEST(Staging, DerivativesAcrossTheSeparationMatchCentralDifferences) {
  const ProblemSpec spec = Spec(Problem());
  const std::vector<std::string> paths = {"upper_stage[1].separation_delay_s",
                                          "motor[2].ignition_delay_s",
                                          "upper_stage[1].vehicle.mass_kg"};
  const Jet d = Distance<Jet>(spec, testing::SeedPaths(spec, paths));
  for (int i = 0; i < 3; ++i) {
    const double h = 1e-4 * std::max(1.0, *GetScalar(spec, paths[i]));
    const double cd = testing::CentralDifference(spec, paths[i], h, [](const ProblemSpec& p) {
      return Distance<double>(p);
    });
    std::printf("[ staging ] d distance / d %s: AD %.10g, central difference %.10g\n",
                paths[i].c_str(), d.v[i], cd);
    // Piecewise-smooth closed form: truncation ~h^2 f''' ~ 1e-8 relative; the runs' own
    // differences (1e-13 tolerances on ~5e4 m) over 2h ~ 1e-7 relative.
    EXPECT_NEAR(d.v[i], cd, 1e-6 * std::abs(cd) + 1e-9) << paths[i];
  }
  EXPECT_NEAR(d.a, Distance<double>(spec), 1e-9 * d.a);
}

}  // namespace
}  // namespace sixdof
