#pragma once
// A solid rocket motor: thrust curve, propellant depletion, grain geometry and the thrust
// line (issue #13). Extension of the report, which models an unpowered body.
//
// Body stations: positions along the body x axis (m, positive forward, toward the nose) from
// a datum the problem chooses (the dry vehicle's `cg_station_m` is on the same axis). The
// thrust line and the grains are fixed in the rolling body.
//
// Thrust F(t) is the curve read linearly between its points and zero outside them, times
// thrust_scale, from the ignition time; with nozzle_exit_area_m2 > 0 and vacuum_thrust the
// curve is the vacuum thrust and F = F_vac - p_ambient A_exit (never below zero).
// Mass flow (outflow, >= 0): mdot = F_curve(t) / v_e with v_e the given
// exhaust_velocity_mps, or I_tot / m_p0 (the curve's total impulse over the propellant
// mass; RocketPy's and OpenRocket's rule), so the propellant left is
//   m_p(t) = m_p0 - I(t) / v_e,   I(t) = integral of F_curve from ignition,
// a closed form (no extra state): never below zero. thrust_scale is a specific-impulse scale:
// it multiplies the thrust, not the mass flow, so the propellant still burns out at the
// curve's end and every quantity is smooth in it. time_scale k (the problem's burn_time_s over
// the curve's end) flies the curve in k times its time at 1/k its thrust: the same impulse and
// propellant, burnt faster or slower (a warm or a cold grain): F(t) = F_curve(tau) / k,
// I(t) = I_curve(tau), tau = (t - t_ignition) / k.

#include <optional>
#include <vector>

#include "sixdof/core/eigen_types.h"

namespace sixdof {

/// Thrust against time from ignition: times strictly increasing, the first >= 0, thrusts
/// >= 0 (problem/motor_curve.h checks and reads it).
struct ThrustCurve {
  std::vector<double> time_s;
  std::vector<double> thrust_n;
};

/// BATES grains (hollow cylinders burning on the bore and, unless radial_only, on both
/// ends; RocketPy's SolidMotor, OpenRocket's BATES). Regression depth x is the same on every
/// burning surface: r_i = r_i0 + x, h = h0 - 2x (h = h0 when radial_only); one grain's mass
/// is rho pi (r_o^2 - r_i^2) h; the grains' centre stays at the propellant station; grain k
/// (0-based of n) sits at d_k = (k - (n-1)/2)(h0 + separation) from it (fixed by the initial
/// height, as RocketPy). Per grain, about its own centre: I_axial = m (r_o^2 + r_i^2)/2,
/// I_transverse = m ((r_o^2 + r_i^2)/4 + h^2/12); plus m d_k^2 transverse.
struct BatesGrains {
  int count = 1;
  double density_kgpm3 = 0.0;
  double outer_radius_m = 0.0;
  double inner_radius_m = 0.0;  ///< initial bore radius r_i0
  double height_m = 0.0;        ///< initial height h0
  double separation_m = 0.0;
  bool radial_only = false;
};

template <typename T>
struct Motor {
  ThrustCurve curve;
  /// Cumulative trapezoid impulse of the curve at its points (N s), same size as the curve;
  /// filled by PrepareMotor.
  std::vector<double> impulse_ns;
  T ignition_time_s = T(0.0);  ///< absolute time of ignition
  T thrust_scale = T(1.0);     ///< multiplies the thrust (not the mass flow)
  T time_scale = T(1.0);       ///< the curve's time axis: burn time = time_scale x its end
  /// Propellant at ignition. With grains, problem loading sets it from their geometry
  /// unless given; a different mass scales the grains' density (their geometry at mass m_p
  /// is that of the unscaled grains at m_p m_g / m_p0).
  T propellant_mass_kg = T(0.0);
  std::optional<T> exhaust_velocity_mps;  ///< absent: I_tot / m_p0
  double nozzle_exit_area_m2 = 0.0;       ///< A_exit: pressure thrust and roll jet damping
  bool vacuum_thrust = false;             ///< the curve is F_vac: F = F_vac - p A_exit
  T nozzle_station_m = T(0.0);            ///< body station of the nozzle exit
  T propellant_station_m = T(0.0);        ///< body station of the propellant's centre
  /// Thrust direction in body axes: d_B ~ (1, tan(misalignment_y), tan(misalignment_z)),
  /// normalized: the angles of the thrust line toward +y_B (in the x-y plane) and +z_B.
  T misalignment_y_rad = T(0.0);
  T misalignment_z_rad = T(0.0);
  /// Lateral offset of the thrust line at the nozzle station (body y, z).
  T offset_y_m = T(0.0);
  T offset_z_m = T(0.0);
  /// Motor casing and nozzle (burns with nothing): mass, its station and inertia about its
  /// own centre (axial, transverse). Zero by default (include it in the dry vehicle).
  T case_mass_kg = T(0.0);
  T case_station_m = T(0.0);
  T case_inertia_axial_kgm2 = T(0.0);
  T case_inertia_transverse_kgm2 = T(0.0);
  /// Absent: the propellant is a point mass at propellant_station_m.
  std::optional<BatesGrains> grains;
};

/// Fills motor->impulse_ns from the curve.
template <typename T>
void PrepareMotor(Motor<T>* motor);

/// Total impulse of the curve (N s), unscaled.
template <typename T>
double CurveImpulse(const Motor<T>& motor);

/// Effective exhaust velocity: the given one, or I_tot / m_p0 (m_p0 > 0).
template <typename T>
T ExhaustVelocity(const Motor<T>& motor);

/// Time of the curve's last point after ignition (s): burnout.
template <typename T>
T BurnoutTime(const Motor<T>& motor);

/// The motor at absolute time t and ambient pressure p.
template <typename T>
struct MotorState {
  T thrust_n;             ///< along the thrust line, >= 0
  T mass_flow_kgps;       ///< outflow, >= 0
  T propellant_mass_kg;   ///< left
  /// Propellant inertia about the propellant's centre, and its rate of change (kg m^2/s).
  T propellant_inertia_axial_kgm2;
  T propellant_inertia_transverse_kgm2;
  T propellant_inertia_axial_rate;
  T propellant_inertia_transverse_rate;
};

template <typename T>
MotorState<T> EvaluateMotor(const Motor<T>& motor, const T& t, const T& ambient_pressure_pa);

/// Initial propellant mass of the grains: n rho pi (r_o^2 - r_i0^2) h0.
double GrainsPropellantMass(const BatesGrains& grains);

/// Thrust direction in body axes (unit vector), from the misalignment angles.
template <typename T>
Vec3<T> ThrustDirectionB(const Motor<T>& motor);

}  // namespace sixdof
