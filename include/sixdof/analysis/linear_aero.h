#pragma once
// Linear (small-angle) aerodynamic derivatives of an aerodynamic model at a Mach number: the
// inputs of the tricyclic theory (shared/reference/linear-theory.md, section 1), the
// resonance analysis and the resonance metrics of the optimizer.
//
// Conventions (aero convention of the linear-theory notes): slopes per rad, damping
// derivatives per unit of (rate d / 2V) as in the report's eq 6, moments about the CG with
// the reference length d of the pitch axis.
//   C_N_alpha = -dC_z/d(alpha_bar) at alpha_bar = 0 (the report's C_z is along -normal force)
//   C_m_alpha =  dC_m/d(alpha_bar) at alpha_bar = 0 (negative: statically stable)
// Table models are differentiated by a one-sided difference over the first 1e-3 rad of
// alpha_bar at theta' = 0 (exact for the report's linear interpolation inside the first
// alpha_bar cell).

#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/vehicle/aero_model.h"

namespace sixdof {

template <typename T>
struct LinearAeroCoefficients {
  T reference_area_m2;
  T reference_length_m;   ///< d (pitch axis reference length of the constant model)
  T axial_force;          ///< C_x at alpha_bar = 0 (along +x_B; -C_D0)
  T normal_force_slope;   ///< C_N_alpha per rad
  T pitching_moment_slope;  ///< C_m_alpha per rad
  T pitch_damping;        ///< C_mq (+ C_m_alpha_dot) per qd/2V
  T magnus_slope;         ///< C_np_alpha: d C_np / d alpha_bar, per rad per pd/2V
  T roll_damping;         ///< C_lp per pd/2V
  T roll_driving;         ///< C_l at zero spin and incidence: C_l_delta delta (+ C_l0)
  T asymmetry_moment;     ///< |C_m0|: the configurational asymmetry's pitching moment coefficient
  /// Non-rolling trim angle of the asymmetry, |C_m0 / C_m_alpha| (rad); 0 without asymmetry.
  T trim_angle_rad;
};

template <typename T>
LinearAeroCoefficients<T> CalcLinearAeroCoefficients(const AeroModel<T>& model, const T& mach);

/// The same about the vehicle's CG at time t: with aero.moment_reference_station_m the
/// static moment is transferred to the (moving) CG, C_m_alpha,cg = C_m_alpha,ref + C_N_alpha
/// (x_ref - x_cg) / d, and the trim angle |C_m0 / C_m_alpha| follows it (issue #13). Without a
/// reference station: CalcLinearAeroCoefficients.
template <typename T>
LinearAeroCoefficients<T> CalcLinearAeroAtCg(const Model<T>& model, const T& mach, const T& t);

}  // namespace sixdof
