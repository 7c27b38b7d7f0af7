// A motor's burn time as a parameter (issue #13 item 2: "burn time ... a parameter like any
// other path"): motor[k].burn_time_s flies the thrust curve stretched to that time at the same
// impulse (a warm or cold grain). Against the closed forms of a constant-thrust motor: the
// thrust, impulse, propellant and mass flow at a time; the rocket equation (the same Delta v
// at the later burnout) and the distance flown; and the AD derivative of the distance with
// respect to burn_time_s against central differences and the closed form's derivative.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/simulate.h"
#include "sixdof/vehicle/motor.h"
#include "support/problem_derivatives.h"

namespace sixdof {
namespace {

// 1000 N for 10 s burning 5 kg (v_e = 2000 m/s) on a 10 kg dry body.
constexpr double kF = 1000.0, kCurveEnd = 10.0, kMp = 5.0, kDry = 10.0, kVe = kF * kCurveEnd / kMp;

TEST(BurnTime, TheStretchedCurveKeepsItsImpulseAndPropellant) {
  Motor<double> m;
  m.curve = {{0.0, kCurveEnd}, {kF, kF}};
  m.propellant_mass_kg = kMp;
  m.ignition_time_s = 1.0;
  m.time_scale = 2.0;
  PrepareMotor(&m);
  EXPECT_DOUBLE_EQ(BurnoutTime(m), 1.0 + 20.0);
  const MotorState<double> s = EvaluateMotor(m, 6.0, 0.0);  // 5 s after ignition: tau = 2.5
  EXPECT_DOUBLE_EQ(s.thrust_n, kF / 2.0);
  EXPECT_DOUBLE_EQ(s.mass_flow_kgps, kF / 2.0 / kVe);  // the same v_e
  EXPECT_DOUBLE_EQ(s.propellant_mass_kg, kMp * (1.0 - 2.5 / kCurveEnd));
  EXPECT_EQ(EvaluateMotor(m, 20.5, 0.0).thrust_n, kF / 2.0);  // still burning at 19.5 s
  EXPECT_EQ(EvaluateMotor(m, 21.5, 0.0).thrust_n, 0.0);
}

std::string Problem(double burn_time_s) {
  return "[earth]\ngravity = \"none\"\nrotation = false\n[atmosphere]\nmodel = \"constant\"\n"
         "[vehicle]\nmass_kg = 10.0\ninertia_x_kgm2 = 0.05\ninertia_y_kgm2 = 2.0\n"
         "inertia_z_kgm2 = 2.0\n[aero]\nmodel = \"constant\"\nreference_area_m2 = 0.01\n"
         "[[motor]]\ntime_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n"
         "burn_time_s = " + std::to_string(burn_time_s) + "\n"
         "[integrator]\nmethod = \"dop853\"\nrelative_tolerance = 1e-13\nabsolute_tolerance = 1e-13\n"
         "[output]\nevery_s = 0.5\n[termination]\ntime_s = 30.0\n";
}

/// Distance at t = 30 s of the closed form: the burn of mass flow m_p / T_b, then coasting.
double ClosedFormDistance(double burn_s) {
  const double m0 = kDry + kMp, mdot = kMp / burn_s;
  const double burn = kVe * (burn_s + (m0 / mdot - burn_s) * std::log(1.0 - mdot * burn_s / m0));
  return burn + kVe * std::log(m0 / kDry) * (30.0 - burn_s);
}

template <typename T>
T Distance(const ProblemSpec& spec, const ParameterSeeds<T>& seeds = {}) {
  const SimulationResult<T> r = Simulate(BuildScenario<T>(spec, seeds));
  EXPECT_TRUE(r.ok()) << r.message;
  return (PositionI(r.samples.back().state) - PositionI(r.samples.front().state)).norm();
}

TEST(BurnTime, RocketEquationAndDistanceWithAStretchedBurn) {
  ProblemSpec spec = ParseProblem(Problem(16.0), "burn.toml");
  ValidateProblem(spec);
  const SimulationResult<double> r = Simulate(BuildScenario<double>(spec));
  ASSERT_TRUE(r.ok()) << r.message;
  bool found = false;
  for (const EventRecord<double>& e : r.events) {
    if (e.name != "burnout_1") continue;
    found = true;
    EXPECT_NEAR(e.time_s, 16.0, 1e-12);
    const double dv = kVe * std::log((kDry + kMp) / kDry);  // unchanged: the same impulse
    EXPECT_NEAR(VelocityI(e.state).norm(), dv, 1e-9 * dv);
  }
  EXPECT_TRUE(found);
  const double expected = ClosedFormDistance(16.0);
  EXPECT_NEAR(Distance<double>(spec), expected, 1e-9 * expected);
}

// d distance / d burn_time_s: one Jet run (the thrust curve's time axis, the burnout event's
// time and the jump of the constant curve's thrust at burnout, dy+/dp = dy-/dp + (f- - f+)
// dt_b/dp) against central differences of double runs and of the closed form.
TEST(BurnTime, DerivativeOfTheDistanceMatchesCentralDifferences) {
  ProblemSpec spec = ParseProblem(Problem(16.0), "burn.toml");
  ValidateProblem(spec);
  const Jet d = Distance<Jet>(spec, testing::SeedPaths(spec, {"motor[1].burn_time_s"}));
  const double h = 1e-3;
  const double cd = testing::CentralDifference(spec, "motor[1].burn_time_s", h,
                                               [](const ProblemSpec& p) { return Distance<double>(p); });
  const double closed = (ClosedFormDistance(16.0 + h) - ClosedFormDistance(16.0 - h)) / (2.0 * h);
  std::printf("[ burn time ] d distance / d burn_time_s: AD %.10g, central difference %.10g, "
              "closed form %.10g\n", d.v[0], cd, closed);
  // Truncation h^2 f'''/6 ~ 1e-9 relative; the runs' differences (1e-13 on ~3e4 m) over 2h
  // ~ 1e-7 relative.
  EXPECT_NEAR(d.v[0], cd, 1e-6 * std::abs(cd));
  EXPECT_NEAR(d.v[0], closed, 1e-6 * std::abs(closed));
}

}  // namespace
}  // namespace sixdof
