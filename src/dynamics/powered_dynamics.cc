#include "dynamics/powered_dynamics.h"

#include "dynamics/launcher_dynamics.h"
#include "sixdof/core/scalar.h"
#include "sixdof/math/rotation.h"

namespace sixdof {
namespace {

/// Mass properties with their rates, thrust loads and jet damping at t.
template <typename T>
PropulsionState<T> MassStateAt(const Model<T>& model, const T& t, const T& pressure_pa) {
  if (model.powered()) return EvaluatePropulsion(model.propulsion, t, pressure_pa);
  PropulsionState<T> s;
  const T zero = T(0.0) * model.mass.mass_kg;
  s.mass_kg = model.mass.mass_kg;
  s.mass_rate_kgps = zero;
  s.cg_station_m = model.propulsion.dry_station_m;
  s.inertia_kgm2 = model.mass.inertia_kgm2;
  s.inertia_rate_kgm2ps = s.jet_damping_kgm2ps = s.thrust_force_B = s.thrust_moment_B =
      Vec3<T>::Constant(zero);
  s.thrust_n = zero;
  return s;
}

}  // namespace

namespace {

/// Forces and moments about the CG with the mass properties at t.
template <typename T>
struct LoadsAtCg {
  PropulsionState<T> mass;
  Vec3<T> force_B;     ///< aerodynamics and thrust
  Vec3<T> net_moment;  ///< M - [Omega] I w - dI/dt w - D w
  Vec3<T> w_frame;     ///< the integration frame's rate (k p, q, r)
};

template <typename T>
LoadsAtCg<T> AssembleLoads(const Model<T>& model, const T& t, const StateVector<T>& y,
                           const FlightCondition<T>& fc, const AeroLoads<T>& loads) {
  LoadsAtCg<T> out;
  out.mass = MassStateAt(model, t, fc.air.pressure_pa);
  const PropulsionState<T>& ms = out.mass;
  out.force_B = loads.force_B + ms.thrust_force_B;
  Vec3<T> moment_B = loads.moment_B + ms.thrust_moment_B;
  if (model.propulsion.moment_reference_station_m) {
    // M_cg = M_ref + (r_ref - r_cg) x F_aero, r_ref - r_cg = (x_ref - x_cg) e_x
    const T arm = *model.propulsion.moment_reference_station_m - ms.cg_station_m;
    moment_B += Vec3<T>(T(0.0) * arm, -arm * loads.force_B.z(), arm * loads.force_B.y());
  }
  const Vec3<T> w = RatesB(y);
  const T k = T(model.k());
  out.w_frame = Vec3<T>(k * w.x(), w.y(), w.z());
  const Vec3<T>& inertia = ms.inertia_kgm2;
  out.net_moment = moment_B - out.w_frame.cross(inertia.cwiseProduct(w)) -
                   (ms.inertia_rate_kgm2ps + ms.jet_damping_kgm2ps).cwiseProduct(w);
  return out;
}

}  // namespace

template <typename T>
StateVector<T> CalcPoweredDerivatives(const Model<T>& model, const T& t, const StateVector<T>& y,
                                      const FlightCondition<T>& fc, const AeroLoads<T>& loads,
                                      Constraint constraint) {
  const LoadsAtCg<T> l = AssembleLoads(model, t, y, fc, loads);
  const Vec3<T>& inertia = l.mass.inertia_kgm2;
  StateVector<T> ydot;
  ydot.template segment<3>(state_index::kPosition) = VelocityI(y);
  if (constraint == Constraint::kFree) {
    ydot.template segment<3>(state_index::kVelocity) =
        fc.R_IB * l.force_B / l.mass.mass_kg + model.earth.CalcGravity(PositionI(y));
    ydot.template segment<3>(state_index::kRates) = l.net_moment.cwiseQuotient(inertia);
  } else {
    const LauncherAccelerations<T> a = CalcLauncherAccelerations(
        model, y, fc, l.force_B, l.net_moment.x(), l.mass.mass_kg, inertia.x(),
        constraint == Constraint::kHeldOnLauncher);
    ydot.template segment<3>(state_index::kVelocity) = a.acceleration_I;
    ydot.template segment<3>(state_index::kRates) = a.angular_acceleration_B;
  }
  SetAttitudeR_IB<T>(TimesSkew(fc.R_IB, l.w_frame), &ydot);
  ydot(state_index::kRollNonrolling) = (T(1.0) - T(model.k())) * y(state_index::kRates);
  return ydot;
}

template <typename T>
T CalcLauncherDrive(const Model<T>& model, const T& t, const StateVector<T>& y) {
  const FlightCondition<T> fc = CalcFlightCondition(model, t, y, ConditionDetail::kDynamics);
  const AeroLoads<T> loads = CalcAeroLoads(model.aero, fc.aero);
  const LoadsAtCg<T> l = AssembleLoads(model, t, y, fc, loads);
  return CalcLauncherAccelerations(model, y, fc, l.force_B, l.net_moment.x(), l.mass.mass_kg,
                                   l.mass.inertia_kgm2.x(), false)
      .drive;
}

template <typename T>
MassProperties<T> MassPropertiesAt(const Model<T>& model, const T& t) {
  if (!model.powered()) return model.mass;
  const PropulsionState<T> s = EvaluatePropulsion(model.propulsion, t, T(0.0));
  return {s.mass_kg, s.inertia_kgm2};
}

template StateVector<double> CalcPoweredDerivatives<double>(
    const Model<double>&, const double&, const StateVector<double>&,
    const FlightCondition<double>&, const AeroLoads<double>&, Constraint);
template StateVector<Jet> CalcPoweredDerivatives<Jet>(const Model<Jet>&, const Jet&,
                                                      const StateVector<Jet>&,
                                                      const FlightCondition<Jet>&,
                                                      const AeroLoads<Jet>&, Constraint);
template double CalcLauncherDrive<double>(const Model<double>&, const double&,
                                          const StateVector<double>&);
template Jet CalcLauncherDrive<Jet>(const Model<Jet>&, const Jet&, const StateVector<Jet>&);
template <typename T>
T CgStationAt(const Model<T>& model, const T& t) {
  if (!model.powered()) return model.propulsion.dry_station_m;
  return EvaluatePropulsion(model.propulsion, t, T(0.0)).cg_station_m;
}

template <typename T>
StateVector<T> SeparationState(const Model<T>& below, const Model<T>& above, const T& t,
                               const StateVector<T>& y) {
  const T shift = CgStationAt(above, t) - CgStationAt(below, t);
  const Vec3<T> r_B(shift, T(0.0) * shift, T(0.0) * shift);
  const Mat3<T> R_IB = AttitudeR_IB(y);
  StateVector<T> out = y;
  out.template segment<3>(state_index::kPosition) += R_IB * r_B;
  out.template segment<3>(state_index::kVelocity) += R_IB * RatesB(y).cross(r_B);
  return out;
}

template StateVector<double> SeparationState<double>(const Model<double>&, const Model<double>&,
                                                     const double&, const StateVector<double>&);
template StateVector<Jet> SeparationState<Jet>(const Model<Jet>&, const Model<Jet>&, const Jet&,
                                               const StateVector<Jet>&);
template double CgStationAt<double>(const Model<double>&, const double&);
template Jet CgStationAt<Jet>(const Model<Jet>&, const Jet&);
template MassProperties<double> MassPropertiesAt<double>(const Model<double>&, const double&);
template MassProperties<Jet> MassPropertiesAt<Jet>(const Model<Jet>&, const Jet&);

}  // namespace sixdof
