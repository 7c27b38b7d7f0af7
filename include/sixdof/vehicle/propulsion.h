#pragma once
// The powered vehicle's mass properties and thrust loads at an instant (issue #13): the dry
// vehicle plus its motors (vehicle/motor.h). Empty (no motor): the model's constant
// MassProperties apply and nothing here is evaluated.
//
// Mass, centre of gravity and inertia about it, with their rates:
//   m = m_dry + sum (m_case,i + m_p,i),   x_cg = (m_dry x_dry + sum m_j x_j) / m
//   I_x = I_x,dry + sum (I_case,a + I_p,a)
//   I_t = I_t,dry + m_dry (x_dry - x_cg)^2 + sum [I_j,t + m_j (x_j - x_cg)^2]
//   dI_t/dt = sum [dI_p,t/dt + dm_p/dt (x_p - x_cg)^2]   (sum m_j (x_j - x_cg) = 0)
// Thrust loads about the CG: F_B = F d_B, M_B = r_nozzle x F_B with
// r_nozzle = (x_nozzle - x_cg, offset_y, offset_z). Jet damping coefficients (dynamics.cc):
// the exhaust leaving through the nozzle carries the angular momentum of the exit plane,
//   roll:       sum mdot r_e^2 / 2      (uniform exit over the nozzle disc, r_e^2 = A_e / pi)
//   transverse: sum mdot (x_nozzle - x_cg)^2.

#include <optional>
#include <vector>

#include "sixdof/core/eigen_types.h"
#include "sixdof/vehicle/motor.h"

namespace sixdof {

template <typename T>
struct Propulsion {
  T dry_mass_kg = T(0.0);
  T dry_station_m = T(0.0);  ///< body station of the dry vehicle's centre of mass
  Vec3<T> dry_inertia_kgm2 = Vec3<T>::Zero();  ///< about the dry centre: I_x, I_y, I_z
  std::vector<Motor<T>> motors;
  /// Station of the aerodynamic moment reference point; absent: the instantaneous CG (the
  /// report's convention). The aerodynamic moment is transferred to the CG.
  std::optional<T> moment_reference_station_m;

  bool empty() const { return motors.empty(); }
};

template <typename T>
struct PropulsionState {
  T mass_kg;
  T mass_rate_kgps;  ///< dm/dt (<= 0)
  T cg_station_m;
  Vec3<T> inertia_kgm2;       ///< about the CG: I_x, I_y, I_z
  Vec3<T> inertia_rate_kgm2ps;  ///< dI/dt
  Vec3<T> jet_damping_kgm2ps;   ///< D: the jet-damping moment is -D .* w (component-wise)
  Vec3<T> thrust_force_B;       ///< N
  Vec3<T> thrust_moment_B;      ///< N m, about the CG
  T thrust_n;                   ///< sum of the motors' thrust magnitudes
};

template <typename T>
PropulsionState<T> EvaluatePropulsion(const Propulsion<T>& propulsion, const T& t,
                                      const T& ambient_pressure_pa);

}  // namespace sixdof
