#pragma once
// Private to the library: the equations of motion on the launcher (dynamics/launcher.h) and
// the vehicle's travel along it.

#include "sixdof/dynamics/flight_condition.h"
#include "sixdof/vehicle/propulsion.h"

namespace sixdof {

/// Travel of the body along the launcher (m): the CG's displacement along the launcher's
/// line minus the CG's own motion along the body axis since t0 (a burning motor moves the
/// CG within the body; the body is what the guides hold).
template <typename T>
T LauncherTravel(const Model<T>& model, const T& t, const StateVector<T>& y);

/// d(v_I)/dt and d(w_B)/dt on the launcher, given the total body force F_B (aerodynamics and
/// thrust), the roll moment M_x about the CG and the mass properties at t (see launcher.h);
/// `held`: at rest before lift-off (no acceleration along the launcher).
template <typename T>
struct LauncherAccelerations {
  Vec3<T> acceleration_I;
  Vec3<T> angular_acceleration_B;
  T drive;  ///< along the launcher, less friction, before holding the vehicle at rest (m/s^2)
};

template <typename T>
LauncherAccelerations<T> CalcLauncherAccelerations(const Model<T>& model, const StateVector<T>& y,
                                                   const FlightCondition<T>& fc,
                                                   const Vec3<T>& force_B, const T& roll_moment,
                                                   const T& mass_kg, const T& roll_inertia,
                                                   bool held);

}  // namespace sixdof
