// The powered vehicle's composition (vehicle/propulsion.h): mass properties of the dry
// vehicle plus motors against RocketPy's, thrust loads and jet damping against hand values.

#include "sixdof/vehicle/propulsion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sixdof/core/scalar.h"

namespace sixdof {
namespace {

// RocketPy's rockets of ../shared/reference/rocketpy/README.md ("Case 1: Valetudo", "Case 2:
// Calisto", source F3 = hpr-sim validation/fixtures/design/rocketpy-rocket-mass.json; the full
// digits are in <case>/case.json). RocketPy's frame is "tail_to_nose": z toward the nose, the
// direction of our body stations, origin at the rocket's CG without motor. A motor point at
// z_m in the motor frame (nozzle_to_combustion_chamber) is at motor_position + z_m.
struct RocketPyCase {
  double rocket_mass, rocket_axial, rocket_transverse;  // rocket without motor, about z = 0
  double motor_position;                                // = nozzle exit
  double motor_dry_mass, motor_cdm, motor_axial, motor_transverse;
  double grains_center;
  BatesGrains grains;
};

/// Valetudo: 8.257 kg, I = (3.675, 3.675, 0.007); motor at -1.024, dry 0.001 kg with zero
/// inertia, CDM 0.42 m forward of the nozzle; 6 grains rho 1707, r_o 0.0214, r_i0 0.00965,
/// h0 0.120, gap 0.006, centre 0.42 m forward of the nozzle.
RocketPyCase Valetudo() {
  return {8.257, 0.007, 3.675, -1.024, 0.001, 0.42, 0.0, 0.0, 0.42,
          BatesGrains{6, 1707.0, 0.0214, 0.00965, 0.120, 0.006, false}};
}

/// Calisto: 14.426 kg, I = (6.321, 6.321, 0.034); motor at -1.373, dry 1.815 kg with
/// I = (0.125, 0.125, 0.002) about its CDM 0.317 m forward of the nozzle; 5 grains rho 1815,
/// r_o 0.033, r_i0 0.015, h0 0.120, gap 0.005, centre 0.397 m forward of the nozzle.
RocketPyCase Calisto() {
  return {14.426, 0.034, 6.321, -1.373, 1.815, 0.317, 0.002, 0.125, 0.397,
          BatesGrains{5, 1815.0, 0.033, 0.015, 0.120, 0.005, false}};
}

/// A curve for the composition: at ignition (t = 0, zero thrust) nothing has burnt, so the
/// mass properties there do not depend on it beyond v_e = I_tot / m_p0 being finite.
ThrustCurve Triangle() { return {{0.0, 0.5, 2.0}, {0.0, 400.0, 0.0}}; }

Propulsion<double> Build(const RocketPyCase& c) {
  Propulsion<double> p;
  p.dry_mass_kg = c.rocket_mass;
  p.dry_station_m = 0.0;
  p.dry_inertia_kgm2 = Vec3<double>(c.rocket_axial, c.rocket_transverse, c.rocket_transverse);
  Motor<double> m;
  m.curve = Triangle();
  m.grains = c.grains;
  m.propellant_mass_kg = GrainsPropellantMass(c.grains);
  m.nozzle_station_m = c.motor_position;
  m.propellant_station_m = c.motor_position + c.grains_center;
  m.case_mass_kg = c.motor_dry_mass;
  m.case_station_m = c.motor_position + c.motor_cdm;  // Calisto: -1.373 + 0.317 = -1.056
  m.case_inertia_axial_kgm2 = c.motor_axial;
  m.case_inertia_transverse_kgm2 = c.motor_transverse;
  PrepareMotor(&m);
  p.motors.push_back(m);
  return p;
}

/// RocketPy's t = 0 values (README tables; full digits from case.json).
struct Expected {
  double propellant, mass, cg, transverse, axial;
};

void ExpectComposition(const RocketPyCase& c, const Expected& e) {
  const Propulsion<double> p = Build(c);
  // m_p0 from the grains: both codes evaluate n rho pi (r_o^2 - r_i^2) h, in another order
  // of the products: 1e-12 relative (the brief's bound; they agree to 1 ulp).
  EXPECT_NEAR(p.motors[0].propellant_mass_kg, e.propellant, 1e-12 * e.propellant);
  const PropulsionState<double> s = EvaluatePropulsion(p, 0.0, 101325.0);
  // The same sums as RocketPy's (parallel axes about its CDM, then shifted to the CG) in
  // another order: rounding only, which the shift can raise by about a digit; 1e-14
  // relative (they agree to 1 or 2 ulps).
  constexpr double kOrder = 1e-14;
  EXPECT_NEAR(s.mass_kg, e.mass, kOrder * e.mass);
  EXPECT_NEAR(s.cg_station_m, e.cg, kOrder * std::abs(e.cg));
  EXPECT_NEAR(s.inertia_kgm2.y(), e.transverse, kOrder * e.transverse);
  EXPECT_NEAR(s.inertia_kgm2.z(), e.transverse, kOrder * e.transverse);
  EXPECT_NEAR(s.inertia_kgm2.x(), e.axial, kOrder * e.axial);
  EXPECT_EQ(s.mass_rate_kgps, 0.0);  // F(0) = 0
  EXPECT_EQ(s.thrust_n, 0.0);
}

TEST(PropulsionTest, ValetudoAtIgnitionMatchesRocketPy) {
  // README Case 1, t = 0: m = 9.666689772 kg, CG z = -0.0880810952, I11 about the CG
  // 4.1813944, I33 0.0073882; m_p0 1.408689772020137 (case.json gives the full digits).
  ExpectComposition(Valetudo(), {1.408689772020137, 9.666689772020137, -0.08808109522296452,
                                 4.181394388056773, 0.007388152140644644});
}

TEST(PropulsionTest, CalistoAtIgnitionMatchesRocketPy) {
  // README Case 2, t = 0 and case.json.
  ExpectComposition(Calisto(), {2.955911961392022, 19.196911961392022, -0.25012408683101733,
                                10.181594657603897, 0.03794203415863456});
}

TEST(PropulsionTest, MassRateAndInertiaRatesDuringTheBurn) {
  const Propulsion<double> p = Build(Calisto());
  // Central difference with dt = 1e-4 s inside the triangle's second segment: truncation
  // ~ (dt / 1 s)^2 = 1e-8, rounding ~ 1e-16 * 10 / dt = 1e-11; so 1e-6 relative.
  const double dt = 1e-4;
  for (const double t : {0.25, 1.2}) {
    const PropulsionState<double> s = EvaluatePropulsion(p, t, 0.0);
    const MotorState<double> ms = EvaluateMotor(p.motors[0], t, 0.0);
    EXPECT_GT(ms.mass_flow_kgps, 0.0);
    EXPECT_EQ(s.mass_rate_kgps, -ms.mass_flow_kgps);
    const PropulsionState<double> a = EvaluatePropulsion(p, t + dt, 0.0);
    const PropulsionState<double> b = EvaluatePropulsion(p, t - dt, 0.0);
    const double dm = (a.mass_kg - b.mass_kg) / (2.0 * dt);
    EXPECT_NEAR(s.mass_rate_kgps, dm, 1e-6 * std::abs(dm));
    for (int i = 0; i < 3; ++i) {
      const double di = (a.inertia_kgm2(i) - b.inertia_kgm2(i)) / (2.0 * dt);
      EXPECT_NEAR(s.inertia_rate_kgm2ps(i), di, 1e-6 * std::abs(di)) << t << " axis " << i;
    }
  }
}

/// A 100 N motor (constant curve) with given v_e = 2000 m/s: mdot = 0.05 kg/s; 1 kg of
/// propellant at station -0.8 (a point mass), nozzle at -1.0 with A_exit 0.002 m^2, thrust
/// line offset (0.003, -0.002) m and misaligned (0.01, -0.02) rad; dry 9 kg at station 0.
Propulsion<double> OffsetMotorVehicle() {
  Propulsion<double> p;
  p.dry_mass_kg = 9.0;
  p.dry_inertia_kgm2 = Vec3<double>(0.05, 4.0, 4.0);
  Motor<double> m;
  m.curve = {{0.0, 10.0}, {100.0, 100.0}};
  m.propellant_mass_kg = 1.0;
  m.exhaust_velocity_mps = 2000.0;
  m.nozzle_station_m = -1.0;
  m.nozzle_exit_area_m2 = 0.002;
  m.propellant_station_m = -0.8;
  m.offset_y_m = 0.003;
  m.offset_z_m = -0.002;
  m.misalignment_y_rad = 0.01;
  m.misalignment_z_rad = -0.02;
  PrepareMotor(&m);
  p.motors.push_back(m);
  return p;
}

TEST(PropulsionTest, ThrustMomentIsTheNozzleArmCrossTheForce) {
  const Propulsion<double> p = OffsetMotorVehicle();
  const double t = 2.0;  // 2 s at 0.05 kg/s: 0.9 kg of propellant left
  const PropulsionState<double> s = EvaluatePropulsion(p, t, 0.0);
  // m = 9 + 0.9 = 9.9 kg; x_cg = 0.9 (-0.8) / 9.9 = -0.072727... m.
  const double x_cg = 0.9 * -0.8 / 9.9;
  EXPECT_NEAR(s.mass_kg, 9.9, 1e-14 * 9.9);  // rounding of a few operations
  EXPECT_NEAR(s.cg_station_m, x_cg, 1e-14);
  // F = 100 (1, tan 0.01, tan -0.02) / |.|; r = (-1 - x_cg, 0.003, -0.002);
  // M = (r_y F_z - r_z F_y, r_z F_x - r_x F_z, r_x F_y - r_y F_x).
  const double n = std::sqrt(1.0 + std::tan(0.01) * std::tan(0.01) + std::tan(0.02) * std::tan(0.02));
  const double fx = 100.0 / n, fy = 100.0 * std::tan(0.01) / n, fz = -100.0 * std::tan(0.02) / n;
  const double rx = -1.0 - x_cg, ry = 0.003, rz = -0.002;
  // Rounding of the products and of the shift about the dry station: 1e-13 N (m).
  EXPECT_NEAR(s.thrust_force_B.x(), fx, 1e-13);
  EXPECT_NEAR(s.thrust_force_B.y(), fy, 1e-13);
  EXPECT_NEAR(s.thrust_force_B.z(), fz, 1e-13);
  EXPECT_NEAR(s.thrust_moment_B.x(), ry * fz - rz * fy, 1e-13);
  EXPECT_NEAR(s.thrust_moment_B.y(), rz * fx - rx * fz, 1e-13);
  EXPECT_NEAR(s.thrust_moment_B.z(), rx * fy - ry * fx, 1e-13);
  EXPECT_EQ(s.thrust_n, 100.0);
  // Jet damping: roll mdot A_e / (2 pi) = 0.05 * 0.002 / (2 pi); pitch, yaw mdot (x_n - x_cg)^2.
  const double roll = 0.05 * 0.002 / (2.0 * std::numbers::pi);
  const double pitch = 0.05 * rx * rx;
  EXPECT_NEAR(s.jet_damping_kgm2ps.x(), roll, 1e-14 * roll);
  EXPECT_NEAR(s.jet_damping_kgm2ps.y(), pitch, 1e-14 * pitch);
  EXPECT_NEAR(s.jet_damping_kgm2ps.z(), pitch, 1e-14 * pitch);
  // Point-mass propellant: transverse rate = dm_p/dt (x_p - x_cg)^2 only; axial 0.
  const double rate = -0.05 * (-0.8 - x_cg) * (-0.8 - x_cg);
  EXPECT_NEAR(s.inertia_rate_kgm2ps.y(), rate, 1e-14 * std::abs(rate));
  EXPECT_EQ(s.inertia_rate_kgm2ps.x(), 0.0);
  EXPECT_EQ(s.mass_rate_kgps, -0.05);
}

TEST(PropulsionTest, JetEvaluationCarriesTheDoubleValues) {
  const Propulsion<double> p = OffsetMotorVehicle();
  Propulsion<Jet> pj;
  pj.dry_mass_kg = Jet(p.dry_mass_kg, 0);  // d/d(dry mass)
  pj.dry_inertia_kgm2 = p.dry_inertia_kgm2.cast<Jet>();
  Motor<Jet> m;
  const Motor<double>& md = p.motors[0];
  m.curve = md.curve;
  m.propellant_mass_kg = Jet(md.propellant_mass_kg);
  m.exhaust_velocity_mps = Jet(*md.exhaust_velocity_mps);
  m.nozzle_station_m = Jet(md.nozzle_station_m);
  m.nozzle_exit_area_m2 = md.nozzle_exit_area_m2;
  m.propellant_station_m = Jet(md.propellant_station_m);
  m.offset_y_m = Jet(md.offset_y_m);
  m.offset_z_m = Jet(md.offset_z_m);
  m.misalignment_y_rad = Jet(md.misalignment_y_rad);
  m.misalignment_z_rad = Jet(md.misalignment_z_rad);
  PrepareMotor(&m);
  pj.motors.push_back(m);
  const PropulsionState<double> s = EvaluatePropulsion(p, 2.0, 0.0);
  const PropulsionState<Jet> j = EvaluatePropulsion(pj, Jet(2.0), Jet(0.0));
  // The same operations (Jet division multiplies by the reciprocal): a few ulps, 1e-14.
  EXPECT_NEAR(j.mass_kg.a, s.mass_kg, 1e-14 * s.mass_kg);
  EXPECT_NEAR(j.cg_station_m.a, s.cg_station_m, 1e-14 * std::abs(s.cg_station_m));
  EXPECT_NEAR(j.inertia_kgm2.y().a, s.inertia_kgm2.y(), 1e-14 * s.inertia_kgm2.y());
  EXPECT_NEAR(j.thrust_moment_B.z().a, s.thrust_moment_B.z(), 1e-14 * std::abs(s.thrust_moment_B.z()));
  // dm/dm_dry = 1; dx_cg/dm_dry = -x_cg / m.
  EXPECT_NEAR(j.mass_kg.v[0], 1.0, 1e-15);
  EXPECT_NEAR(j.cg_station_m.v[0], -s.cg_station_m / s.mass_kg, 1e-15);
}

}  // namespace
}  // namespace sixdof
