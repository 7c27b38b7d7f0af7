// Powered flight (issue #13) against closed forms (Tsiolkovsky, superposition, misalignment
// with and without spin, jet damping, rail exit and lift-off), the mass-property columns, and
// the powered right-hand side on double and Jet. The problems are TOML as a user writes them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sixdof/core/scalar.h"
#include "sixdof/dynamics/dynamics.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"
#include "sixdof/vehicle/propulsion.h"

namespace sixdof {
namespace {

/// A dry 10 kg body (I = 0.05, 2, 2 kg m^2, CG at station 0) with one motor, no aerodynamic
/// loads (every coefficient 0) unless `aero` adds some, by default without gravity or rotation.
struct Case {
  std::string motor, initial;  ///< lines of the [[motor]] table and of [initial]
  double end_s = 10.0;
  std::string earth = "gravity = \"none\"\nrotation = false\n";
  std::string extra, aero;  ///< further sections ([launcher]); lines of [aero]
  double every_s = 0.5;
};

ProblemSpec Spec(const Case& c) {
  const std::string text =
      "[earth]\n" + c.earth + "[atmosphere]\nmodel = \"constant\"\n" +
      "[vehicle]\nmass_kg = 10.0\ninertia_x_kgm2 = 0.05\ninertia_y_kgm2 = 2.0\n"
      "inertia_z_kgm2 = 2.0\n[aero]\nmodel = \"constant\"\nreference_area_m2 = 0.01\n" +
      c.aero + "[[motor]]\n" + c.motor + "[initial]\n" + c.initial + c.extra +
      "[integrator]\nmethod = \"dop853\"\nrelative_tolerance = 1e-13\nabsolute_tolerance = 1e-13\n"
      "[output]\nevery_s = " + std::to_string(c.every_s) +
      "\n[termination]\ntime_s = " + std::to_string(c.end_s) + "\n";
  ProblemSpec spec = ParseProblem(text, "powered.toml");
  ValidateProblem(spec);
  return spec;
}

struct Flight { Scenario<double> scenario; SimulationResult<double> result; };

Flight Fly(const Case& c) {
  Flight f{BuildScenario<double>(Spec(c)), {}};
  f.result = Simulate(f.scenario);
  EXPECT_TRUE(f.result.ok()) << f.result.message;
  EXPECT_GT(f.result.samples.size(), 4u);
  return f;
}

const EventRecord<double>* FindEvent(const SimulationResult<double>& r, const std::string& name) {
  for (const EventRecord<double>& e : r.events) if (e.name == name) return &e;
  ADD_FAILURE() << "no event " << name;
  return nullptr;
}

// F = 1000 N for T_b = 10 s burning m_p = 5 kg of a 15 kg vehicle: v_e = F T_b / m_p = 2000 m/s
// (the default I_tot / m_p0), mdot = F / v_e = 0.5 kg/s.
constexpr double kF = 1000.0, kBurn = 10.0, kMp = 5.0, kDry = 10.0;
constexpr double kVe = kF * kBurn / kMp, kMdot = kF / kVe, kM0 = kDry + kMp;
const char* const kConstantMotor = "time_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n";

/// Distance along the thrust line from rest: v_e [t + (m0/mdot - t) ln(1 - mdot t/m0)] in the
/// burn, then coasting at dv = v_e ln(m0/m1).
double RocketDistance(double t) {
  const double tb = std::min(t, kBurn);
  const double x = kVe * (tb + (kM0 / kMdot - tb) * std::log(1.0 - kMdot * tb / kM0));
  return x + kVe * std::log(kM0 / kDry) * (t - tb);
}

double RocketSpeed(double t) { return -kVe * std::log(1.0 - kMdot * std::min(t, kBurn) / kM0); }

/// Without gravity or a moment (the thrust along x_B, through the CG): p(t) = p0 + v0 t + x(t) d,
/// the coast at v0 superposed on the rocket's own motion along the fixed thrust line d.
void ExpectRocketLine(const SimulationResult<double>& r) {
  const StateVector<double>& y0 = r.samples.front().state;
  const Vec3<double> d = AttitudeR_IB(y0).col(0), v0 = VelocityI(y0);
  double worst = 0.0;
  for (const TrajectorySample<double>& s : r.samples) {
    const double t = s.time_s;
    const Vec3<double> error = PositionI(s.state) - PositionI(y0) - v0 * t - RocketDistance(t) * d;
    worst = std::max(worst, error.norm());
    // The position is ~6.4e6 m (ulp 9.3e-10 m), 7 km travelled; DOP853 at 1e-13 is far below
    // its allowance (6.4e-7 m a step) on this smooth flight (measured 8e-9 m): 1e-7 m.
    EXPECT_LT(error.norm(), 1e-7) << t;
    // Velocity errors ~1e-13 relative (measured): 1e-9 of dv = 811 m/s is the brief's bound.
    EXPECT_LT((VelocityI(s.state) - v0 - RocketSpeed(t) * d).norm(), 1e-9 * 811.0) << t;
  }
  std::printf("[ powered ] along the thrust line: max position error %.1e m\n", worst);
}

TEST(PoweredFlight, TsiolkovskySpeedAndDistanceInVacuum) {
  const Flight f = Fly({.motor = kConstantMotor, .end_s = 14.0});
  const EventRecord<double>* burnout = FindEvent(f.result, "burnout_1");
  ASSERT_NE(burnout, nullptr);
  EXPECT_NEAR(burnout->time_s, kBurn, 1e-12);  // a time event, located to the root finder's 1e-12
  const double dv = kVe * std::log(kM0 / kDry), speed = VelocityI(burnout->state).norm();
  std::printf("[ powered ] Tsiolkovsky dv %.12g, simulated %.1e relative off\n", dv, speed / dv - 1.0);
  EXPECT_NEAR(speed, dv, 1e-9 * dv);  // the brief's bound (measured 5e-13)
  ExpectRocketLine(f.result);
}

TEST(PoweredFlight, ThrustAndCrossVelocitySuperpose) {
  const Flight f = Fly({.motor = kConstantMotor,
                        .initial = "yaw_deg = 30\npitch_deg = 20\nvelocity_north_mps = 40\n"
                                   "velocity_east_mps = -25\nvelocity_down_mps = 10\n",
                        .end_s = 13.0});
  const StateVector<double>& y0 = f.result.samples.front().state;
  const Vec3<double> d = AttitudeR_IB(y0).col(0), v0 = VelocityI(y0);
  EXPECT_GT((v0 - v0.dot(d) * d).norm(), 40.0);  // mostly across the thrust line
  ExpectRocketLine(f.result);
}

TEST(PoweredFlight, MisalignedThrustPitchesANonSpinningBodyUniformly) {
  // Constant mass (v_e = 1e12 m/s: mdot = 1e-10 kg/s) and the propellant at the CG: the thrust
  // line through the nozzle 1 m aft of the CG, tilted eps = 0.5 deg toward +z_B, gives
  // F_B = F (cos eps, 0, sin eps) at r = (-1, 0, 0): M = r x F = (0, F l sin eps, 0), so with
  // p = r = 0 Euler's equations give q = M t / I_y exactly and the body turns by
  // theta = M t^2 / (2 I_y) about y_B: x_B(t) = cos(theta) x_B0 - sin(theta) z_B0.
  const Flight f = Fly({.motor = "time_s = [0, 10]\nthrust_n = [100, 100]\npropellant_mass_kg = 1\n"
                                 "exhaust_velocity_mps = 1e12\nnozzle_station_m = -1.0\n"
                                 "propellant_station_m = 0\nmisalignment_z_deg = 0.5\n",
                        .end_s = 4.0});
  const double moment = 100.0 * 1.0 * std::sin(0.5 * std::numbers::pi / 180.0);
  const Mat3<double> r0 = AttitudeR_IB(f.result.samples.front().state);
  double worst_q = 0.0;
  for (const TrajectorySample<double>& s : f.result.samples) {
    const double t = s.time_s;
    const Vec3<double> w = RatesB(s.state);
    const double q = moment * t / 2.0, theta = moment * t * t / 4.0;
    if (t > 0.0) worst_q = std::max(worst_q, std::abs(w.y() - q) / q);
    // Jet damping mdot l^2 = 1e-10 kg m^2/s changes q by D t / (2 I_y) = 1e-10: so 1e-9.
    EXPECT_NEAR(w.y(), q, 1e-9 * q) << t;
    EXPECT_LT(std::hypot(w.x(), w.z()), 1e-12) << t;  // exactly 0 in the equations
    const Vec3<double> x_b = AttitudeR_IB(s.state).col(0);
    // theta reaches 3.5 rad; the attitude's integration error is ~1e-12 rad.
    EXPECT_NEAR(x_b.dot(r0.col(0)), std::cos(theta), 1e-9) << t;
    EXPECT_NEAR(x_b.dot(r0.col(2)), -std::sin(theta), 1e-9) << t;
  }
  std::printf("[ powered ] misalignment: max relative error of q %.2e\n", worst_q);
}

TEST(PoweredFlight, SpinAveragesOutAMisalignedThrustLine) {
  // The nozzle at the CG (no moment), spin p = 20 rad/s, eps = 1 deg toward +y_B, constant
  // mass m = 15 kg: y_B(t) = cos(pt) y_B0 + sin(pt) z_B0, so the lateral velocity is
  // (F sin eps / (m p)) (sin pt y_B0 + (1 - cos pt) z_B0), never above 2 F sin eps / (m p).
  const Flight f = Fly({.motor = "time_s = [0, 10]\nthrust_n = [1000, 1000]\npropellant_mass_kg = 5\n"
                                 "exhaust_velocity_mps = 1e12\nmisalignment_y_deg = 1\n",
                        .initial = "p_radps = 20\n",
                        .end_s = 3.0,
                        .every_s = 0.05});
  const double eps = std::numbers::pi / 180.0, p = 20.0, m = 15.0;
  const double scale = kF * std::sin(eps) / (m * p);  // 0.058 m/s
  const Mat3<double> r0 = AttitudeR_IB(f.result.samples.front().state);
  double worst = 0.0, largest = 0.0;
  for (const TrajectorySample<double>& s : f.result.samples) {
    const double t = s.time_s;
    const Vec3<double> v = VelocityI(s.state);
    const double vy = v.dot(r0.col(1)), vz = v.dot(r0.col(2));
    worst = std::max({worst, std::abs(vy - scale * std::sin(p * t)),
                      std::abs(vz - scale * (1.0 - std::cos(p * t)))});
    largest = std::max(largest, std::hypot(vy, vz));
    // Velocity errors ~1e-12 m/s against an axial 200 m/s; the spin phase p t is integrated
    // to ~1e-11 rad: 1e-8 of the lateral scale (6e-10 m/s).
    EXPECT_NEAR(vy, scale * std::sin(p * t), 1e-8 * scale) << t;
    EXPECT_NEAR(vz, scale * (1.0 - std::cos(p * t)), 1e-8 * scale) << t;
    EXPECT_NEAR(v.dot(r0.col(0)), kF * std::cos(eps) * t / m, 1e-9 * kF * t / m + 1e-12) << t;
    EXPECT_NEAR(RatesB(s.state).x(), p, 1e-12) << t;
  }
  std::printf("[ powered ] spinning misalignment: lateral error %.1e m/s of %.3g\n", worst, scale);
  EXPECT_LE(largest, 2.0 * scale * (1.0 + 1e-8));
  EXPECT_GT(largest, 1.9 * scale);  // the samples come near the bound (p t = pi at 0.157 s)
  EXPECT_LT(largest, 0.05 * kF * std::sin(eps) * 3.0 / m);  // far below F_lat t / m = 3.5 m/s
}

TEST(PoweredFlight, JetDampingOfAConingBody) {
  // The propellant a point mass at the dry CG (station 0): the CG stays, I = (0.05, 2, 2)
  // stays, dI/dt = 0. Nozzle l_e = 1 m aft, A = 0.01 m^2, mdot = 0.5 kg/s: I dw/dt = -D w
  // with D = (mdot A / (2 pi), mdot l_e^2, mdot l_e^2), and with I_y = I_z the gyroscopic
  // terms only turn (q, r): |w_t| = w0 exp(-l_e^2 dm / I_t), p = p0 exp(-(A/pi)/2 dm / I_x).
  const Flight f = Fly({.motor = std::string(kConstantMotor) +
                                 "nozzle_station_m = -1.0\npropellant_station_m = 0\n"
                                 "nozzle_exit_area_m2 = 0.01\n",
                        .initial = "p_radps = 20\nq_radps = 1\n",
                        .end_s = 12.0});
  double worst_t = 0.0, worst_p = 0.0;
  for (const TrajectorySample<double>& s : f.result.samples) {
    const double dm = kMdot * std::min(s.time_s, kBurn);
    const double wt = std::exp(-dm / 2.0);  // to 0.082 at burnout
    const double p = 20.0 * std::exp(-0.5 * (0.01 / std::numbers::pi) * dm / 0.05);
    const Vec3<double> w = RatesB(s.state);
    worst_t = std::max(worst_t, std::abs(std::hypot(w.y(), w.z()) - wt) / wt);
    worst_p = std::max(worst_p, std::abs(w.x() - p) / p);
    // Smooth exponentials integrated at 1e-13: 1e-8 relative (the brief's bound).
    EXPECT_NEAR(std::hypot(w.y(), w.z()), wt, 1e-8 * wt) << s.time_s;
    EXPECT_NEAR(w.x(), p, 1e-8 * p) << s.time_s;
  }
  std::printf("[ powered ] jet damping: max relative error transverse %.2e, roll %.2e\n",
              worst_t, worst_p);
}

/// Constant mass m = 11 kg (v_e = 1e12 m/s) on a 5 m launcher at 80 deg, on a sphere with
/// inverse-square gravity and no rotation.
Case RailCase(const std::string& curve) {
  return {.motor = curve + "propellant_mass_kg = 1\nexhaust_velocity_mps = 1e12\n",
          .end_s = 1.0,
          .earth = "model = \"sphere\"\ngravity = \"inverse_square\"\nrotation = false\n",
          .extra = "[launcher]\nlength_m = 5\nelevation_deg = 80\n",
          .every_s = 0.01};
}

constexpr double kRailM = 11.0, kRailL = 5.0, kRadius = 6371007.1809;
const double kSinElevation = std::sin(80.0 * std::numbers::pi / 180.0);
const double kG0 = 398600441800000.0 / (kRadius * kRadius);  // GM / R^2 at the launch point
// Along the rail g falls by 2 s sin(theta) / R (<= 1.5e-6 relative) and the vertical turns by
// s cos(theta) / R: to first order in s / R, s'' = a + c s with c = g (2 sin^2 - cos^2)(theta) / R
// (which moves t and v by 1e-8 to 4e-8); the terms left out, (s / R)^2, are ~1e-12.
const double kC = kG0 * (3.0 * kSinElevation * kSinElevation - 1.0) / kRadius;

/// The exit where L - travel changes sign; travel is a difference of 6.4e6 m positions (ulp
/// 9.3e-10 m), so the located time is good to ~2e-9 m / v and the speed to a times that.
void ExpectRailExit(const EventRecord<double>* exit, double t0, double t_exit, double v_exit,
                    double a_exit) {
  ASSERT_NE(exit, nullptr);
  const double speed = VelocityI(exit->state).norm(), dt = 2e-9 / v_exit;
  std::printf("[ powered ] rail exit: t %.1e, v %.1e relative from the closed form\n",
              (exit->time_s - t0) / t_exit - 1.0, speed / v_exit - 1.0);
  EXPECT_NEAR(exit->time_s, t0 + t_exit, dt + 1e-12 * t_exit);
  EXPECT_NEAR(speed, v_exit, a_exit * dt + 1e-12 * v_exit);
}

TEST(PoweredFlight, RailExitSpeedAndTimeUnderConstantThrust) {
  const Flight f = Fly(RailCase("time_s = [0, 5]\nthrust_n = [1000, 1000]\n"));
  const EventRecord<double>* exit = FindEvent(f.result, "rail_exit");
  if (exit == nullptr) return;  // FindEvent failed the test
  const double a = kF / kRailM - kG0 * kSinElevation, speed = VelocityI(exit->state).norm();
  // With g constant, sqrt(2 L / a) and sqrt(2 a L): a rises by <= g 1.5e-6 = 1.5e-5 m/s^2 along
  // the rail, 1.9e-7 of a = 81.2 m/s^2, moving t ~ a^-1/2 and v ~ a^1/2 by half that: 2e-7.
  EXPECT_NEAR(exit->time_s, std::sqrt(2.0 * kRailL / a), 2e-7 * exit->time_s);
  EXPECT_NEAR(speed, std::sqrt(2.0 * a * kRailL), 2e-7 * speed);
  // With g to first order: s = (a / c)(cosh(w t) - 1), w = sqrt(c).
  const double w = std::sqrt(kC), t_exit = std::acosh(1.0 + kC * kRailL / a) / w;
  ExpectRailExit(exit, 0.0, t_exit, a / w * std::sinh(w * t_exit), a + kC * kRailL);
  // It left along the rail: the velocity is the launcher's direction (no lateral force).
  const Vec3<double> u = AttitudeR_IB(f.result.samples.front().state).col(0);
  EXPECT_NEAR(VelocityI(exit->state).normalized().dot(u), 1.0, 1e-12);
}

TEST(PoweredFlight, ThrustBelowWeightHoldsTheVehicleUntilLiftOff) {
  // F = k m t with k m = 2000 N/s until 1 s: held at rest while k t < g sin(theta).
  const Flight f = Fly(RailCase("time_s = [0, 1, 5]\nthrust_n = [0, 2000, 2000]\n"));
  const EventRecord<double>* lift_off = FindEvent(f.result, "lift_off");
  ASSERT_NE(lift_off, nullptr);
  const double k = 2000.0 / kRailM, t_lo = kG0 * kSinElevation / k;  // 0.053 s
  // At rest g is the launch point's exactly; the root is located to 1e-12 s.
  EXPECT_NEAR(lift_off->time_s, t_lo, 1e-11);
  const StateVector<double>& y0 = f.result.samples.front().state;
  int held = 0;
  for (const TrajectorySample<double>& s : f.result.samples) {
    if (s.time_s > lift_off->time_s) break;
    ++held;
    EXPECT_EQ(VelocityI(s.state).norm(), 0.0) << s.time_s;
    EXPECT_EQ((PositionI(s.state) - PositionI(y0)).norm(), 0.0) << s.time_s;
  }
  EXPECT_GE(held, 5);
  // Then s'' = k tau + c s (tau = t - t_lo): s = k tau^3 / 6 (1 + c tau^2 / 20) and
  // v = k tau^2 / 2 (1 + c tau^2 / 12), to (c tau^2)^2 ~ 1e-12.
  const double tau0 = std::cbrt(6.0 * kRailL / k), tau = tau0 * (1.0 - kC * tau0 * tau0 / 60.0);
  ExpectRailExit(FindEvent(f.result, "rail_exit"), t_lo, tau,
                 0.5 * k * tau * tau * (1.0 + kC * tau * tau / 12.0), k * tau);
  std::printf("[ powered ] lift-off %.1e s from the closed form\n", lift_off->time_s - t_lo);
}

/// BATES grains (1.344 kg), a case and a regressive curve, on the rotating WGS-84 Earth.
const char* const kGrainMotor =
    "time_s = [0, 0.2, 2.0, 2.5]\nthrust_n = [0, 800, 600, 0]\nnozzle_station_m = -1.0\n"
    "propellant_station_m = -0.6\ncase_mass_kg = 0.5\ncase_station_m = -0.55\n"
    "case_inertia_axial_kgm2 = 0.001\ncase_inertia_transverse_kgm2 = 0.02\ngrain_count = 4\n"
    "grain_density_kgpm3 = 1700\ngrain_outer_radius_m = 0.027\ngrain_inner_radius_m = 0.01\n"
    "grain_height_m = 0.1\ngrain_separation_m = 0.004\n";

TEST(PoweredFlight, MassColumnsFollowThePropulsionModel) {
  const Flight f = Fly({.motor = kGrainMotor, .initial = "altitude_m = 1000\npitch_deg = 60\n",
                        .end_s = 3.0, .earth = "", .every_s = 0.1});
  const Model<double>& model = f.scenario.model;
  double previous_mass = 1e300;
  for (const TrajectorySample<double>& s : f.result.samples) {
    const OutputRow<double> row = CalcOutputRow(model, s);
    const PropulsionState<double> p = EvaluatePropulsion(model.propulsion, s.time_s, row[kColPressure]);
    const int columns[] = {kColMass, kColCgStation, kColInertiaX, kColInertiaY, kColInertiaZ, kColThrust};
    const double expected[] = {p.mass_kg, p.cg_station_m, p.inertia_kgm2.x(), p.inertia_kgm2.y(),
                               p.inertia_kgm2.z(), p.thrust_n};
    for (int i = 0; i < 6; ++i) {  // the same function of the same time: equal to rounding
      EXPECT_DOUBLE_EQ(row[columns[i]], expected[i]) << OutputColumnNames()[columns[i]] << " " << s.time_s;
    }
    EXPECT_LE(row[kColMass], previous_mass) << s.time_s;
    previous_mass = row[kColMass];
  }
  // Independently at ignition and after burnout (a few roundings: 1e-13).
  const double grains = 4 * 1700.0 * std::numbers::pi * (0.027 * 0.027 - 0.01 * 0.01) * 0.1;
  const OutputRow<double> first = CalcOutputRow(model, f.result.samples.front());
  EXPECT_NEAR(first[kColMass], 10.5 + grains, 1e-13);
  EXPECT_NEAR(first[kColCgStation], (-0.6 * grains - 0.55 * 0.5) / (10.5 + grains), 1e-13);
  EXPECT_EQ(first[kColThrust], 0.0);
  const OutputRow<double> last = CalcOutputRow(model, f.result.samples.back());
  const double cg = -0.55 * 0.5 / 10.5;
  EXPECT_NEAR(last[kColTime], 3.0, 1e-12);
  EXPECT_NEAR(last[kColMass], 10.5, 1e-13);
  EXPECT_NEAR(last[kColCgStation], cg, 1e-13);
  EXPECT_NEAR(last[kColInertiaX], 0.051, 1e-13);
  EXPECT_NEAR(last[kColInertiaY], 2.02 + 10.0 * cg * cg + 0.5 * (cg + 0.55) * (cg + 0.55), 1e-13);
}

/// A grain motor with every thrust-line option, aerodynamics with a moment reference, and a
/// launcher with friction and roll.
ProblemSpec RhsSpec() {
  return Spec({.motor = std::string(kGrainMotor) +
                        "misalignment_y_deg = 0.5\nmisalignment_z_deg = -0.3\noffset_y_m = 0.002\n"
                        "nozzle_exit_area_m2 = 0.002\nvacuum_thrust = true\n",
               .initial = "latitude_deg = 30\nlongitude_deg = 10\naltitude_m = 100\np_radps = 2\n",
               .earth = "",
               .extra = "[launcher]\nlength_m = 3\nelevation_deg = 85\nazimuth_deg = 40\n"
                        "friction_coefficient = 0.1\nallow_roll = true\n",
               .aero = "reference_length_m = 0.1\ndrag_coefficient = 0.4\n"
                       "normal_force_slope_per_rad = 8\npitching_moment_slope_per_rad = -20\n"
                       "roll_damping_per_rad = -2\npitch_damping_per_rad = -50\n"
                       "yaw_damping_per_rad = -50\nmoment_reference_station_m = 0.5\n"});
}

StateVector<double> Rhs(const ProblemSpec& spec, double t, const StateVector<double>& y,
                        Constraint constraint) {
  const Scenario<double> s = BuildScenario<double>(spec);
  return CalcTimeDerivatives<double>(s.model, t, y, nullptr, nullptr, AeroSwitch::kOn, constraint);
}

void ExpectJetRhsMatches(const ProblemSpec& spec, double t, const StateVector<double>& y,
                         Constraint constraint) {
  const std::string paths[kJetSize] = {"motor[1].thrust_scale", "motor[1].propellant_mass_kg",
                                       "motor[1].misalignment_y_deg", "vehicle.mass_kg"};
  ParameterSeeds<Jet> seeds;
  for (int i = 0; i < kJetSize; ++i) seeds[paths[i]] = Jet(*GetScalar(spec, paths[i]), i);
  const Scenario<Jet> sj = BuildScenario<Jet>(spec, seeds);
  const StateVector<Jet> fj = CalcTimeDerivatives<Jet>(sj.model, Jet(t), StateVector<Jet>(y.cast<Jet>()),
                                                  nullptr, nullptr, AeroSwitch::kOn, constraint);
  const StateVector<double> f = Rhs(spec, t, y, constraint);
  double worst_value = 0.0, worst_derivative = 0.0;
  for (int j = 0; j < kStateSize; ++j) {  // the same operations: rounding, 1e-14 (floor 1e-14)
    worst_value = std::max(worst_value, std::abs(fj(j).a - f(j)) / std::max(std::abs(f(j)), 1.0));
  }
  EXPECT_LT(worst_value, 1e-14);
  for (int i = 0; i < kJetSize; ++i) {
    const double x = *GetScalar(spec, paths[i]), h = 1e-4 * x;
    ProblemSpec plus = spec, minus = spec;
    SetScalar(plus, paths[i], x + h);
    SetScalar(minus, paths[i], x - h);
    const StateVector<double> cd = (Rhs(plus, t, y, constraint) - Rhs(minus, t, y, constraint)) / (2.0 * h);
    const double largest = cd.cwiseAbs().maxCoeff();
    EXPECT_GT(largest, 0.0) << paths[i];
    for (int j = 0; j < kStateSize; ++j) {
      // Truncation (h/x)^2 = 1e-8 relative, rounding 1e-16 |f| / h <= 1e-10: 1e-6 relative,
      // with a floor of 1e-9 of the column's largest for the components that vanish.
      const double error = std::abs(fj(j).v[i] - cd(j)) / std::max(std::abs(cd(j)), 1e-3 * largest);
      EXPECT_LT(error, 1e-6) << paths[i] << " component " << j << ": " << fj(j).v[i] << " vs " << cd(j);
      worst_derivative = std::max(worst_derivative, error);
    }
  }
  std::printf("[ powered ] Jet rhs (constraint %d): values %.1e, derivatives %.1e relative\n",
              static_cast<int>(constraint), worst_value, worst_derivative);
}

TEST(PoweredFlight, JetRightHandSideMatchesDoubleAndCentralDifferences) {
  const ProblemSpec spec = RhsSpec();
  const Scenario<double> s = BuildScenario<double>(spec);
  const StateVector<double>& y0 = s.initial_state;
  const Mat3<double> r = AttitudeR_IB(y0);
  const double t = 0.3;  // burning, inside a segment of the curve
  // On the launcher: moving at 5 m/s along it.
  StateVector<double> on_rail = y0;
  on_rail.segment<3>(state_index::kVelocity) += 5.0 * r.col(0);
  ExpectJetRhsMatches(spec, t, on_rail, Constraint::kOnLauncher);
  // Free: 60 m/s with an angle of attack, and coning rates.
  StateVector<double> flying = y0;
  flying.segment<3>(state_index::kVelocity) += 60.0 * r.col(0) + 3.0 * r.col(1) - 2.0 * r.col(2);
  flying.segment<3>(state_index::kRates) = Vec3<double>(2.0, 0.3, -0.2);
  ExpectJetRhsMatches(spec, t, flying, Constraint::kFree);
}

}  // namespace
}  // namespace sixdof
