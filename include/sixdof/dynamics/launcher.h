#pragma once
// The launcher (issue #13): a rail or tube fixed to the Earth. Until the vehicle has
// travelled `length_m` along it, the centre of mass moves on the launcher's line (1-DOF), the
// body keeps the launcher's attitude (rotating with the Earth) and, when allow_roll, may only
// roll about its axis; the launcher's reaction balances every force across the line
// (gravity, lateral aerodynamics, the Coriolis and centrifugal terms). Along the line:
//   s'' = u . (f - omega_E x (omega_E x p_E)) - mu |N| / m,    f = F / m + g  (Earth frame)
// with N the reaction across the line and mu the friction coefficient; a vehicle at rest that
// the forces would push back stays at rest (RocketPy's rule). No tip-off: the vehicle leaves
// with the launcher's attitude and rates.

#include "sixdof/core/eigen_types.h"

namespace sixdof {

template <typename T>
struct Launcher {
  double length_m = 0.0;              ///< travel until the vehicle leaves it; 0: no launcher
  double friction_coefficient = 0.0;  ///< Coulomb friction mu against the reaction
  bool allow_roll = false;            ///< the vehicle may roll about its axis on the launcher
  Vec3<T> direction_E = Vec3<T>::Zero();  ///< unit vector along the launcher, Earth-fixed
  Vec3<T> origin_E = Vec3<T>::Zero();     ///< initial centre of mass, Earth-fixed
  T initial_cg_station_m = T(0.0);        ///< the CG's body station at t0

  bool present() const { return length_m > 0.0; }
};

}  // namespace sixdof
