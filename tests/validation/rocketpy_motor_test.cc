// The thrust curves RocketPy flew (../shared/reference/rocketpy/<case>/thrust.csv, with the
// (0, 0) point RocketPy puts first), read by problem/motor_curve.h and integrated by the
// motor model, against the totals of ../shared/reference/rocketpy/README.md ("Thrust curves
// actually flown", "Case 1"/"Case 2" tables; sources F2, F3, F7).

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "sixdof/problem/motor_curve.h"
#include "sixdof/vehicle/motor.h"
#include "support/reference.h"

namespace sixdof {
namespace {

struct CurveCase {
  const char* file;
  double total_impulse_ns;  ///< README / case.json: the trapezoid integral with the (0, 0) point
  double burnout_s;
  std::optional<std::size_t> points;  ///< the curve's plus RocketPy's (0, 0), when published
  std::optional<double> peak_n;  ///< when the README gives it
  BatesGrains grains;       ///< for v_e = I_tot / m_p0
  double exhaust_velocity_mps;  ///< case.json motor.exhaust_velocity_m_s
};

void CheckCurve(const std::filesystem::path& path, const CurveCase& c) {
  const ThrustCurve curve = ReadThrustCurveFile(path, c.file);
  ASSERT_GE(curve.time_s.size(), 2u);
  if (c.points) EXPECT_EQ(curve.time_s.size(), *c.points);
  EXPECT_EQ(curve.time_s.front(), 0.0);  // RocketPy's (0, 0), written in the file
  EXPECT_EQ(curve.thrust_n.front(), 0.0);
  if (c.peak_n) EXPECT_EQ(*std::max_element(curve.thrust_n.begin(), curve.thrust_n.end()), *c.peak_n);
  Motor<double> motor;
  motor.curve = curve;
  motor.propellant_mass_kg = GrainsPropellantMass(c.grains);
  PrepareMotor(&motor);
  // Both sums are the trapezoid rule over the same points, added in order: 1e-12 relative
  // allows for a different grouping of the products (~50 terms of rounding 1e-16).
  EXPECT_NEAR(CurveImpulse(motor), c.total_impulse_ns, 1e-12 * c.total_impulse_ns);
  EXPECT_EQ(BurnoutTime(motor), c.burnout_s);  // the last time as read, exactly
  EXPECT_NEAR(ExhaustVelocity(motor), c.exhaust_velocity_mps, 1e-12 * c.exhaust_velocity_mps);
  // Everything burnt at the last point: the cumulative impulse there is the total.
  EXPECT_NEAR(EvaluateMotor(motor, c.burnout_s, 0.0).propellant_mass_kg, 0.0,
              1e-12 * motor.propellant_mass_kg);
}

TEST(ThrustCurveRocketPyTest, ValetudoK400C) {
  SIXDOF_REQUIRE_REFERENCE(path, "reference/rocketpy/valetudo/thrust.csv");
  // README: I_tot = 1307.2574510000004 N s, burn 0-3.259 s, v_e = 927.9953 m/s (case.json
  // 927.9952740235508); 6 grains rho 1707, r_o 0.0214, r_i0 0.00965, h0 0.120, gap 0.006.
  CheckCurve(path, {"valetudo/thrust.csv", 1307.2574510000004, 3.259, std::nullopt, std::nullopt,
                    BatesGrains{6, 1707.0, 0.0214, 0.00965, 0.120, 0.006, false}, 927.9952740235508});
}

TEST(ThrustCurveRocketPyTest, CalistoM1378LR) {
  SIXDOF_REQUIRE_REFERENCE(path, "reference/rocketpy/calisto/thrust.csv");
  // README: I_tot = 5362.290276000001 N s, burn 0-4.079 s, peak 2318.606 N over 46 points
  // (47 with the (0, 0)); v_e = 1814.0900 m/s (case.json 1814.089981717435); 5 grains
  // rho 1815, r_o 0.033, r_i0 0.015, h0 0.120, gap 0.005.
  CheckCurve(path, {"calisto/thrust.csv", 5362.290276000001, 4.079, 47, 2318.606,
                    BatesGrains{5, 1815.0, 0.033, 0.015, 0.120, 0.005, false}, 1814.089981717435});
}

}  // namespace
}  // namespace sixdof
