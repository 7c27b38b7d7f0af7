#include "dynamics/launcher_dynamics.h"

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
T LauncherTravel(const Model<T>& model, const T& t, const StateVector<T>& y) {
  const Launcher<T>& launcher = model.launcher;
  const Vec3<T> p_E = model.earth.CalcR_IE(t).transpose() * PositionI(y);
  // The CG moves within the body as propellant burns; the guides hold the body.
  return launcher.direction_E.dot(p_E - launcher.origin_E) -
         (CgStationAt(model, t) - launcher.initial_cg_station_m);
}

template <typename T>
LauncherAccelerations<T> CalcLauncherAccelerations(const Model<T>& model, const StateVector<T>& y,
                                                   const FlightCondition<T>& fc,
                                                   const Vec3<T>& force_B, const T& roll_moment,
                                                   const T& mass_kg, const T& roll_inertia,
                                                   bool held) {
  const Launcher<T>& launcher = model.launcher;
  const Vec3<T> p_I = PositionI(y);
  const Vec3<T> omega_I = model.earth.RotationVector().template cast<T>();
  const Vec3<T> u_I = fc.R_IE * launcher.direction_E;
  const Vec3<T> v_earth_I = VelocityI(y) - omega_I.cross(p_I);
  const Vec3<T> centripetal_I = omega_I.cross(omega_I.cross(p_I));
  const Vec3<T> coriolis_I = T(2.0) * omega_I.cross(v_earth_I);
  // Specific force relative to the rotating Earth: gravitation, body forces, apparent terms.
  const Vec3<T> f_rel_I =
      fc.R_IB * force_B / mass_kg + model.earth.CalcGravity(p_I) - coriolis_I - centripetal_I;
  const T along = u_I.dot(f_rel_I);
  const T speed = u_I.dot(v_earth_I);
  LauncherAccelerations<T> out;
  out.drive = along;
  if (launcher.friction_coefficient > 0.0) {
    const Vec3<T> across = f_rel_I - along * u_I;  // the reaction cancels it
    const T friction = T(launcher.friction_coefficient) *
                       SafeNorm3(across.x(), across.y(), across.z());
    // Sliding friction opposes the (forward) motion; at rest it holds until overcome.
    out.drive = along - friction;
  }
  T accel = out.drive;
  // Held before lift-off; and a vehicle that comes back to rest with the forces pushing it
  // back stays at rest (RocketPy's rule).
  if (held || (Value(accel) < 0.0 && Value(speed) <= 0.0)) accel = T(0.0) * accel;

  out.acceleration_I = accel * u_I + coriolis_I + centripetal_I;
  // The body turns with the Earth, w_B = omega_E,B + p_rel e_x:
  // dw_B/dt = dp_rel/dt e_x - w_B x omega_E,B.
  const Vec3<T> w = RatesB(y);
  const Vec3<T> omega_B = fc.R_IB.transpose() * omega_I;
  const T roll_accel = launcher.allow_roll ? roll_moment / roll_inertia : T(0.0) * roll_moment;
  out.angular_acceleration_B = Vec3<T>(roll_accel, T(0.0), T(0.0)) - w.cross(omega_B);
  return out;
}

template double LauncherTravel<double>(const Model<double>&, const double&,
                                       const StateVector<double>&);
template Jet LauncherTravel<Jet>(const Model<Jet>&, const Jet&, const StateVector<Jet>&);
template LauncherAccelerations<double> CalcLauncherAccelerations<double>(
    const Model<double>&, const StateVector<double>&, const FlightCondition<double>&,
    const Vec3<double>&, const double&, const double&, const double&, bool);
template LauncherAccelerations<Jet> CalcLauncherAccelerations<Jet>(
    const Model<Jet>&, const StateVector<Jet>&, const FlightCondition<Jet>&, const Vec3<Jet>&,
    const Jet&, const Jet&, const Jet&, bool);

}  // namespace sixdof
