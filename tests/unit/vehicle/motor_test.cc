// The solid motor model (vehicle/motor.h): thrust curve, impulse, propellant depletion, BATES
// grain geometry and inertia, against values worked out by hand.

#include "sixdof/vehicle/motor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "sixdof/core/scalar.h"

namespace sixdof {
namespace {

constexpr double kPi = std::numbers::pi;

/// 0 N at 0 s, 100 N at 1 s, 50 N at 3 s. By hand (u = tau - 1 on the second segment):
///   F = 100 tau,            I = 50 tau^2             (0 <= tau <= 1)
///   F = 100 - 25 u,         I = 50 + 100 u - 12.5 u^2  (1 <= tau <= 3)
/// trapezoid impulse at the points 0, 50, 50 + (100 + 50)/2 * 2 = 200 N s.
ThrustCurve ThreePointCurve() { return {{0.0, 1.0, 3.0}, {0.0, 100.0, 50.0}}; }

double HandImpulse(double tau) {
  if (tau <= 1.0) return 50.0 * tau * tau;
  const double u = tau - 1.0;
  return 50.0 + 100.0 * u - 12.5 * u * u;
}

double HandThrust(double tau) { return tau <= 1.0 ? 100.0 * tau : 100.0 - 25.0 * (tau - 1.0); }

/// Three grains: rho 1800 kg/m^3, r_o 0.03, r_i0 0.01, h0 0.1, separation 0.005 m.
BatesGrains ThreeGrains() {
  BatesGrains g;
  g.count = 3;
  g.density_kgpm3 = 1800.0;
  g.outer_radius_m = 0.03;
  g.inner_radius_m = 0.01;
  g.height_m = 0.1;
  g.separation_m = 0.005;
  return g;
}

/// n rho pi (r_o^2 - r_i0^2) h0 = 3 * 1800 * pi * (9e-4 - 1e-4) * 0.1 = 0.432 pi kg.
const double kGrainMass = 0.432 * kPi;

template <typename T>
Motor<T> CurveMotor(const T& propellant_kg) {
  Motor<T> m;
  m.curve = ThreePointCurve();
  m.propellant_mass_kg = propellant_kg;
  PrepareMotor(&m);
  return m;
}

/// The grain motor of the derivative checks, ignited at 0.5 s.
template <typename T>
Motor<T> GrainMotor(const T& propellant_kg, const T& scale, const T& misalign_y, const T& misalign_z) {
  Motor<T> m = CurveMotor(propellant_kg);
  m.ignition_time_s = T(0.5);
  m.thrust_scale = scale;
  m.misalignment_y_rad = misalign_y;
  m.misalignment_z_rad = misalign_z;
  m.grains = ThreeGrains();
  return m;
}

// Rounding tolerance of a value computed by a handful of operations on O(1) numbers: 1e-14
// relative (a few ulps, with margin).
constexpr double kRoundoff = 1e-14;

TEST(MotorTest, TrapezoidImpulseOfThreePointCurve) {
  const Motor<double> m = CurveMotor(4.0);
  ASSERT_EQ(m.impulse_ns.size(), 3u);
  EXPECT_EQ(m.impulse_ns[0], 0.0);
  EXPECT_EQ(m.impulse_ns[1], 50.0);   // (0 + 100)/2 * 1, exact in binary
  EXPECT_EQ(m.impulse_ns[2], 200.0);  // 50 + (100 + 50)/2 * 2, exact
  EXPECT_EQ(CurveImpulse(m), 200.0);
  EXPECT_EQ(ExhaustVelocity(m), 50.0);  // I_tot / m_p0 = 200 / 4
  Motor<double> given = m;
  given.exhaust_velocity_mps = 60.0;
  EXPECT_EQ(ExhaustVelocity(given), 60.0);
  given.ignition_time_s = 2.0;
  EXPECT_EQ(BurnoutTime(given), 5.0);  // 2 + 3
}

TEST(MotorTest, ThrustIsLinearBetweenPointsAndZeroOutside) {
  Motor<double> m = CurveMotor(4.0);
  m.ignition_time_s = 2.0;
  auto thrust = [&](double t) { return EvaluateMotor(m, t, 0.0).thrust_n; };
  EXPECT_EQ(thrust(1.9), 0.0);    // before ignition
  EXPECT_NEAR(thrust(2.5), 50.0, kRoundoff * 50.0);
  EXPECT_EQ(thrust(3.0), 100.0);  // exactly at a point
  EXPECT_NEAR(thrust(4.0), 75.0, kRoundoff * 75.0);
  EXPECT_EQ(thrust(5.0), 50.0);   // the last point itself
  EXPECT_EQ(thrust(5.0001), 0.0); // after it
  // A curve whose first time is after 0 is not given a (0, 0) point: zero thrust before it.
  Motor<double> late;
  late.curve = {{0.5, 1.0}, {10.0, 20.0}};
  late.propellant_mass_kg = 1.0;
  PrepareMotor(&late);
  EXPECT_EQ(EvaluateMotor(late, 0.4, 0.0).thrust_n, 0.0);
  EXPECT_EQ(EvaluateMotor(late, 0.5, 0.0).thrust_n, 10.0);
  EXPECT_NEAR(EvaluateMotor(late, 0.75, 0.0).thrust_n, 15.0, kRoundoff * 15.0);
  EXPECT_EQ(CurveImpulse(late), 7.5);  // (10 + 20)/2 * 0.5
}

TEST(MotorTest, PropellantLeftAndMassFlowFollowTheClosedForm) {
  // m_p0 = 4 kg, v_e = I_tot / m_p0 = 50 m/s: m_p = 4 - I(tau)/50, mdot = F/50.
  const Motor<double> m = CurveMotor(4.0);
  for (const double tau : {0.25, 0.5, 1.0, 1.7, 2.0, 2.9}) {
    const MotorState<double> s = EvaluateMotor(m, tau, 0.0);
    EXPECT_NEAR(s.propellant_mass_kg, 4.0 - HandImpulse(tau) / 50.0, kRoundoff * 4.0) << tau;
    EXPECT_NEAR(s.mass_flow_kgps, HandThrust(tau) / 50.0, kRoundoff * 2.0) << tau;
    EXPECT_EQ(s.propellant_inertia_axial_kgm2, 0.0);  // a point mass without grains
    EXPECT_EQ(s.propellant_inertia_transverse_rate, 0.0);
  }
  EXPECT_EQ(EvaluateMotor(m, 0.5, 0.0).propellant_mass_kg, 3.75);  // 4 - 12.5/50
  EXPECT_EQ(EvaluateMotor(m, 2.0, 0.0).propellant_mass_kg, 1.25);  // 4 - 137.5/50
  const MotorState<double> before = EvaluateMotor(m, -0.1, 0.0);
  EXPECT_EQ(before.propellant_mass_kg, 4.0);
  EXPECT_EQ(before.mass_flow_kgps, 0.0);
  const MotorState<double> end = EvaluateMotor(m, 3.0, 0.0);  // all 200 N s delivered
  EXPECT_EQ(end.propellant_mass_kg, 0.0);
  EXPECT_EQ(end.mass_flow_kgps, 0.0);
  EXPECT_EQ(end.thrust_n, 50.0);
  const MotorState<double> after = EvaluateMotor(m, 3.5, 0.0);
  EXPECT_EQ(after.propellant_mass_kg, 0.0);
  EXPECT_EQ(after.mass_flow_kgps, 0.0);
  EXPECT_EQ(after.thrust_n, 0.0);

  // Given v_e = 60 m/s and thrust_scale 1.2 (a specific-impulse scale): the thrust is
  // scaled, the mass flow is the curve's: m_p = 4 - I/60, mdot = F/60.
  Motor<double> scaled = m;
  scaled.exhaust_velocity_mps = 60.0;
  scaled.thrust_scale = 1.2;
  const MotorState<double> s = EvaluateMotor(scaled, 2.0, 0.0);
  EXPECT_NEAR(s.thrust_n, 90.0, kRoundoff * 90.0);                   // 1.2 * 75
  EXPECT_NEAR(s.propellant_mass_kg, 4.0 - 137.5 / 60.0, kRoundoff * 4.0);
  EXPECT_NEAR(s.mass_flow_kgps, 1.25, kRoundoff * 1.25);             // 75 / 60
  // With v_e = I_tot / m_p0 the scaled motor still burns out exactly at the curve's end: at
  // tau = 2.5 the burnt mass is 4 * 171.875 / 200 = 3.4375 kg.
  Motor<double> over = m;
  over.thrust_scale = 1.2;
  const MotorState<double> o = EvaluateMotor(over, 2.5, 0.0);
  EXPECT_NEAR(o.propellant_mass_kg, 0.5625, kRoundoff * 4.0);
  EXPECT_NEAR(o.mass_flow_kgps, 1.25, kRoundoff * 1.25);  // 62.5 * 4 / 200
  EXPECT_NEAR(o.thrust_n, 75.0, kRoundoff * 75.0);        // 1.2 * 62.5
  EXPECT_EQ(EvaluateMotor(over, 3.0, 0.0).propellant_mass_kg, 0.0);
}

TEST(MotorTest, VacuumThrustLosesTheExitPressureForce) {
  Motor<double> m = CurveMotor(4.0);
  m.nozzle_exit_area_m2 = 0.01;
  m.vacuum_thrust = true;
  const double p = 2000.0;  // p A_exit = 20 N
  const MotorState<double> s = EvaluateMotor(m, 0.5, p);
  EXPECT_NEAR(s.thrust_n, 30.0, kRoundoff * 50.0);         // 50 - 20
  EXPECT_NEAR(s.mass_flow_kgps, 1.0, kRoundoff);           // from the vacuum 50 N: 50/50
  EXPECT_EQ(EvaluateMotor(m, 0.1, p).thrust_n, 0.0);      // 10 - 20 < 0: no negative thrust
  EXPECT_EQ(EvaluateMotor(m, 3.5, p).thrust_n, 0.0);      // after burnout: 0, not -20
  EXPECT_EQ(EvaluateMotor(m, -1.0, p).thrust_n, 0.0);     // before ignition
  m.vacuum_thrust = false;                                 // the curve is the delivered thrust
  EXPECT_NEAR(EvaluateMotor(m, 0.5, p).thrust_n, 50.0, kRoundoff * 50.0);
}

TEST(MotorTest, GrainMassAndInertiaAtIgnitionAndBurnout) {
  EXPECT_NEAR(GrainsPropellantMass(ThreeGrains()), kGrainMass, kRoundoff * kGrainMass);
  const Motor<double> m = GrainMotor(kGrainMass, 1.0, 0.0, 0.0);
  const MotorState<double> s = EvaluateMotor(m, 0.5, 0.0);  // at ignition, tau = 0
  EXPECT_EQ(s.propellant_mass_kg, kGrainMass);
  // Per grain m_g = M/3; r_o^2 + r_i^2 = 9e-4 + 1e-4 = 1e-3 m^2.
  //   axial:      3 m_g (1e-3)/2 = M * 5e-4
  //   transverse: 3 m_g (1e-3/4 + 0.1^2/12) + m_g ((-0.105)^2 + 0 + 0.105^2), the grain
  //               centres at d_k = (k - 1)(0.1 + 0.005) m
  //             = M (2.5e-4 + 8.3333...e-4) + M/3 * 0.02205 = M * 8.43333...e-3
  const double axial = kGrainMass * 5e-4;
  const double transverse = kGrainMass * (2.5e-4 + 0.01 / 12.0) + kGrainMass / 3.0 * 2.0 * 0.105 * 0.105;
  EXPECT_NEAR(s.propellant_inertia_axial_kgm2, axial, kRoundoff * axial);
  EXPECT_NEAR(s.propellant_inertia_transverse_kgm2, transverse, kRoundoff * transverse);
  EXPECT_NEAR(transverse, kGrainMass * 8.4333333333333333e-3, kRoundoff * transverse);
  EXPECT_EQ(s.propellant_inertia_axial_rate, 0.0);  // F(0) = 0: nothing burns yet
  // After the curve: every 200 N s delivered, m_p = M (1 - 200/200) = 0 exactly.
  for (const double t : {3.5, 10.0}) {
    const MotorState<double> b = EvaluateMotor(m, t, 0.0);
    EXPECT_EQ(b.propellant_mass_kg, 0.0);
    EXPECT_EQ(b.propellant_inertia_axial_kgm2, 0.0);
    EXPECT_EQ(b.propellant_inertia_transverse_kgm2, 0.0);
    EXPECT_EQ(b.propellant_inertia_axial_rate, 0.0);
    EXPECT_EQ(b.propellant_inertia_transverse_rate, 0.0);
  }
}

TEST(MotorTest, RegressionDepthReproducesThePropellantMass) {
  // The depth is read back from the axial inertia I_a = m_p (r_o^2 + r_i^2)/2, then the
  // grains' mass at that depth must be m_p. 1e-12 relative: the solve converges to rounding
  // (~1e-16), the read-back loses at most ~r_o^2/(r_o^2 - r_i^2) < 1e3 of that near burnout.
  for (const bool radial_only : {false, true}) {
    Motor<double> m = GrainMotor(kGrainMass, 1.0, 0.0, 0.0);
    m.grains->radial_only = radial_only;
    const BatesGrains& g = *m.grains;
    for (const double t : {0.6, 1.0, 1.5, 2.2, 3.0, 3.45}) {
      const MotorState<double> s = EvaluateMotor(m, t, 0.0);
      ASSERT_GT(s.propellant_mass_kg, 0.0);
      const double ro2 = g.outer_radius_m * g.outer_radius_m;
      const double ri2 = 2.0 * s.propellant_inertia_axial_kgm2 / s.propellant_mass_kg - ro2;
      const double x = std::sqrt(ri2) - g.inner_radius_m;
      EXPECT_GE(x, -1e-12);
      EXPECT_LE(x, 0.02 + 1e-12);  // x_max = min(r_o - r_i0, h0/2) = 0.02 m
      const double h = radial_only ? g.height_m : g.height_m - 2.0 * x;
      const double mass = g.count * g.density_kgpm3 * kPi * (ro2 - ri2) * h;
      EXPECT_NEAR(mass, s.propellant_mass_kg, 1e-12 * s.propellant_mass_kg) << t << " " << radial_only;
      // The transverse inertia is the header's formula at the same geometry.
      const double offsets = 2.0 * 0.105 * 0.105 / 3.0;  // mean d_k^2
      const double transverse = s.propellant_mass_kg * ((ro2 + ri2) / 4.0 + h * h / 12.0 + offsets);
      EXPECT_NEAR(s.propellant_inertia_transverse_kgm2, transverse, 1e-12 * transverse);
    }
  }
}

TEST(MotorTest, InertiaRatesMatchCentralDifferencesInTime) {
  // Central difference with dt = 1e-4 s inside a segment (the curve is smooth there):
  // truncation ~ (dt/tau)^2 ~ 1e-7 relative at worst, rounding ~ 1e-16 * 4 s / dt ~ 1e-11;
  // so 1e-6 relative.
  const double dt = 1e-4;
  for (const bool radial_only : {false, true}) {
    Motor<double> m = GrainMotor(kGrainMass, 1.0, 0.0, 0.0);
    m.grains->radial_only = radial_only;
    for (const double t : {1.0, 2.0, 2.8}) {
      const MotorState<double> s = EvaluateMotor(m, t, 0.0);
      const MotorState<double> a = EvaluateMotor(m, t + dt, 0.0);
      const MotorState<double> b = EvaluateMotor(m, t - dt, 0.0);
      const double da = (a.propellant_inertia_axial_kgm2 - b.propellant_inertia_axial_kgm2) / (2.0 * dt);
      const double dtr =
          (a.propellant_inertia_transverse_kgm2 - b.propellant_inertia_transverse_kgm2) / (2.0 * dt);
      const double dm = (a.propellant_mass_kg - b.propellant_mass_kg) / (2.0 * dt);
      EXPECT_NEAR(s.propellant_inertia_axial_rate, da, 1e-6 * std::abs(da)) << t;
      EXPECT_NEAR(s.propellant_inertia_transverse_rate, dtr, 1e-6 * std::abs(dtr)) << t;
      EXPECT_NEAR(-s.mass_flow_kgps, dm, 1e-6 * std::abs(dm)) << t;
      EXPECT_LT(s.propellant_inertia_axial_rate, 0.0);
    }
  }
}

/// The motor's outputs as one list, for the derivative checks.
template <typename T>
std::vector<T> Outputs(const Motor<T>& m, double t) {
  const MotorState<T> s = EvaluateMotor(m, T(t), T(0.0));
  const Vec3<T> d = ThrustDirectionB(m);
  return {s.thrust_n, s.mass_flow_kgps, s.propellant_mass_kg, s.propellant_inertia_axial_kgm2,
          s.propellant_inertia_transverse_kgm2, s.propellant_inertia_axial_rate,
          s.propellant_inertia_transverse_rate, d.x(), d.y(), d.z()};
}

TEST(MotorTest, JetValuesAndDerivativesMatchDoubleAndCentralDifferences) {
  const double mp0 = kGrainMass, scale = 1.05, my = 0.01, mz = -0.02;
  const double t = 2.0;  // tau = 1.5: mid second segment, grains part burnt
  const std::vector<double> base = Outputs(GrainMotor(mp0, scale, my, mz), t);
  const std::vector<Jet> jet =
      Outputs(GrainMotor(Jet(mp0, 0), Jet(scale, 1), Jet(my, 2), Jet(mz, 3)), t);
  ASSERT_EQ(base.size(), jet.size());
  // Parameters and steps: 1e-6 of each parameter's size. Central differences then carry
  // truncation ~1e-12 and rounding ~1e-16/1e-6 = 1e-10 relative to f/p; so 1e-6 relative to
  // the derivative, plus 1e-8 of f/p for derivatives that vanish.
  const std::vector<std::function<Motor<double>(double)>> perturbed = {
      [&](double h) { return GrainMotor(mp0 + h, scale, my, mz); },
      [&](double h) { return GrainMotor(mp0, scale + h, my, mz); },
      [&](double h) { return GrainMotor(mp0, scale, my + h, mz); },
      [&](double h) { return GrainMotor(mp0, scale, my, mz + h); }};
  const std::vector<double> parameter = {mp0, scale, my, mz};
  for (std::size_t k = 0; k < perturbed.size(); ++k) {
    const double h = 1e-6 * std::abs(parameter[k]);
    const std::vector<double> plus = Outputs(perturbed[k](h), t);
    const std::vector<double> minus = Outputs(perturbed[k](-h), t);
    for (std::size_t i = 0; i < base.size(); ++i) {
      if (k == 0) {  // the same operations in both: values equal to rounding
        EXPECT_NEAR(jet[i].a, base[i], kRoundoff * std::abs(base[i])) << "output " << i;
      }
      const double fd = (plus[i] - minus[i]) / (2.0 * h);
      const double tolerance = 1e-6 * std::abs(fd) + 1e-8 * std::abs(base[i] / parameter[k]);
      EXPECT_NEAR(jet[i].v[static_cast<int>(k)], fd, tolerance) << "output " << i << " parameter " << k;
    }
  }
  EXPECT_NE(jet[2].v[0], 0.0);  // the propellant left depends on m_p0 ...
  EXPECT_NE(jet[0].v[1], 0.0);  // ... the thrust on the scale (not the mass flow) ...
  EXPECT_EQ(jet[3].v[1], 0.0);
  EXPECT_NE(jet[8].v[2], 0.0);  // ... and the direction on the misalignment
}

TEST(MotorTest, ThrustDirectionFromTheMisalignmentAngles) {
  Motor<double> m;
  m.misalignment_y_rad = 0.1;
  m.misalignment_z_rad = -0.2;
  const Vec3<double> d = ThrustDirectionB(m);
  const double n = std::sqrt(1.0 + std::tan(0.1) * std::tan(0.1) + std::tan(0.2) * std::tan(0.2));
  EXPECT_NEAR(d.x(), 1.0 / n, kRoundoff);
  EXPECT_NEAR(d.y(), std::tan(0.1) / n, kRoundoff);
  EXPECT_NEAR(d.z(), -std::tan(0.2) / n, kRoundoff);
  EXPECT_EQ(ThrustDirectionB(Motor<double>{}), Vec3<double>(1.0, 0.0, 0.0));
}

}  // namespace
}  // namespace sixdof
