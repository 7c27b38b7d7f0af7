#include "sixdof/dynamics/dynamics.h"

#include "dynamics/powered_dynamics.h"
#include "sixdof/core/scalar.h"
#include "sixdof/math/rotation.h"

namespace sixdof {

template <typename T>
StateVector<T> CalcTimeDerivatives(const Model<T>& model, const T& t, const StateVector<T>& y,
                                   FlightCondition<T>* condition, AeroLoads<T>* loads_out,
                                   AeroSwitch aero, Constraint constraint) {
  const FlightCondition<T> fc = CalcFlightCondition(
      model, t, y, condition != nullptr ? ConditionDetail::kFull : ConditionDetail::kDynamics);
  bool aero_on = aero == AeroSwitch::kOn;
  if (aero == AeroSwitch::kByAltitude) {
    aero_on = !model.aero.force_free_above_m ||
              Value(fc.geodetic.altitude_m) <= *model.aero.force_free_above_m;
  }
  const AeroLoads<T> loads = aero_on ? CalcAeroLoads(model.aero, fc.aero) : AeroLoads<T>{};
  if (model.powered() || constraint != Constraint::kFree) {
    if (condition != nullptr) *condition = fc;
    if (loads_out != nullptr) *loads_out = loads;
    return CalcPoweredDerivatives(model, t, y, fc, loads, constraint);
  }

  const Vec3<T> p_I = PositionI(y);
  const Vec3<T> w = RatesB(y);
  const Vec3<T>& inertia = model.mass.inertia_kgm2;
  const T k = T(model.k());
  // Angular velocity of the integration frame: (k p, q, r).
  const Vec3<T> w_frame(k * w.x(), w.y(), w.z());

  StateVector<T> ydot;
  ydot.template segment<3>(state_index::kPosition) = VelocityI(y);
  ydot.template segment<3>(state_index::kVelocity) =
      fc.R_IB * loads.force_B / model.mass.mass_kg + model.earth.CalcGravity(p_I);
  const Vec3<T> h = inertia.cwiseProduct(w);
  const Vec3<T> wdot = (loads.moment_B - w_frame.cross(h)).cwiseQuotient(inertia);
  ydot.template segment<3>(state_index::kRates) = wdot;
  SetAttitudeR_IB<T>(TimesSkew(fc.R_IB, w_frame), &ydot);
  ydot(state_index::kRollNonrolling) = (T(1.0) - k) * w.x();

  if (condition != nullptr) *condition = fc;
  if (loads_out != nullptr) *loads_out = loads;
  return ydot;
}

template StateVector<double> CalcTimeDerivatives<double>(const Model<double>&, const double&,
                                                         const StateVector<double>&,
                                                         FlightCondition<double>*,
                                                         AeroLoads<double>*, AeroSwitch,
                                                         Constraint);
template StateVector<Jet> CalcTimeDerivatives<Jet>(const Model<Jet>&, const Jet&,
                                                   const StateVector<Jet>&, FlightCondition<Jet>*,
                                                   AeroLoads<Jet>*, AeroSwitch, Constraint);

}  // namespace sixdof
