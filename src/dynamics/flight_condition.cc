#include "sixdof/dynamics/flight_condition.h"

#include <cmath>
#include <type_traits>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"

namespace sixdof {

template <typename T>
void CalcAeroAngles(const Vec3<T>& v, unsigned needs, AeroInput<T>* out) {
  using std::atan2;
  const T zero = T(0.0) * v.x();
  const bool at_rest = Value(v.x()) == 0.0 && Value(v.y()) == 0.0 && Value(v.z()) == 0.0;
  const bool alpha_beta = (needs & kNeedsAlphaBeta) != 0 && !at_rest;
  out->alpha_rad = alpha_beta ? atan2(v.z(), v.x()) : zero;
  out->beta_rad = alpha_beta ? atan2(v.y(), v.x()) : zero;
  if ((needs & kNeedsTotalAoa) != 0 && !at_rest) {
    const T cross = SafeHypot(v.y(), v.z());
    out->total_aoa_rad = atan2(cross, v.x());
  } else {
    out->total_aoa_rad = zero;
  }
  if ((needs & kNeedsAeroRoll) == 0 || (Value(v.y()) == 0.0 && Value(v.z()) == 0.0)) {
    out->aero_roll_rad = zero;  // no crossflow: the plane of alpha_bar is undefined (eq 10)
  } else {
    T phi = atan2(v.y(), v.z());
    if (Value(phi) < 0.0) phi += T(2.0 * units::kPi);
    out->aero_roll_rad = phi;
  }
}

template <typename T>
void CalcAeroAngles(const Vec3<T>& v, AeroInput<T>* out) {
  CalcAeroAngles(v, kAllAeroAngles, out);
}

template <typename T>
FlightCondition<T> CalcFlightCondition(const Model<T>& model, const T& t, const StateVector<T>& y,
                                       ConditionDetail detail) {
  const bool full = detail == ConditionDetail::kFull;
  FlightCondition<T> fc;
  const Vec3<T> p_I = PositionI(y);
  const Vec3<T> v_I = VelocityI(y);
  fc.R_IB = AttitudeR_IB(y);
  if constexpr (std::is_same_v<T, double>) {
    fc.R_IE = model.earth.CalcR_IE(t);
    fc.p_E = fc.R_IE.transpose() * p_I;
  } else if (t.v.isZero(0.0)) {
    // The right-hand side's time has no derivatives: R_IE in double, a third of the work of
    // the Jet product (the same values).
    const Mat3<double> R_IE = model.earth.CalcR_IE(Value(t));
    fc.R_IE = R_IE.template cast<T>();
    fc.p_E = R_IE.transpose() * p_I;
  } else {
    fc.R_IE = model.earth.CalcR_IE(t);
    fc.p_E = fc.R_IE.transpose() * p_I;
  }
  // The equations of motion use the local axes only to turn the wind (eq 16).
  const bool axes = full || !model.wind.empty();
  using Detail = EarthModel::VerticalDetail;
  const auto vertical = model.earth.CalcLocalVertical(
      fc.p_E, full ? Detail::kAll : (axes ? Detail::kAxes : Detail::kHeight));
  fc.geodetic = vertical.position;
  fc.R_EN = vertical.R_EN;

  // omega_E about the polar axis: omega_I x p_I = w_z (-p_y, p_x, 0)  (eq 13)
  const double w_z = model.earth.rotation_rate_radps;
  const Vec3<T> v_earth_I(v_I.x() + w_z * p_I.y(), v_I.y() - w_z * p_I.x(), v_I.z());
  fc.wind_N = model.wind.CalcVelocityNed(fc.geodetic.altitude_m);
  Vec3<T> v_rel_I = v_earth_I;  // eq 16
  if (axes) {
    const Mat3<T> R_IN = fc.R_IE * fc.R_EN;
    fc.v_earth_N = R_IN.transpose() * v_earth_I;
    if (!model.wind.empty()) v_rel_I -= R_IN * fc.wind_N;
  } else {
    fc.v_earth_N = Vec3<T>::Zero();
  }
  fc.air = model.atmosphere.Calc(fc.geodetic.altitude_m);

  AeroInput<T>& a = fc.aero;
  a.v_air_B = fc.R_IB.transpose() * v_rel_I;  // eq 17
  a.airspeed_mps = SafeNorm3(a.v_air_B.x(), a.v_air_B.y(), a.v_air_B.z());  // eq 18
  a.mach = a.airspeed_mps / fc.air.speed_of_sound_mps;                      // eq 19
  a.dynamic_pressure_pa = T(0.5) * fc.air.density_kgpm3 * a.airspeed_mps * a.airspeed_mps;
  const unsigned needs = full ? kAllAeroAngles : NeededAeroAngles(model.aero);
  if (needs == kNoAeroAngles) {
    a.alpha_rad = a.beta_rad = a.total_aoa_rad = a.aero_roll_rad = T(0.0);
  } else {
    CalcAeroAngles(a.v_air_B, needs, &a);
  }
  a.roll_nonrolling_rad = y(state_index::kRollNonrolling);
  a.w_B = RatesB(y);
  a.w_air_B = a.w_B - w_z * fc.R_IB.row(2).transpose();  // R_IB^T omega_I
  return fc;
}

template void CalcAeroAngles<double>(const Vec3<double>&, AeroInput<double>*);
template void CalcAeroAngles<double>(const Vec3<double>&, unsigned, AeroInput<double>*);
template void CalcAeroAngles<Jet>(const Vec3<Jet>&, unsigned, AeroInput<Jet>*);
template void CalcAeroAngles<Jet>(const Vec3<Jet>&, AeroInput<Jet>*);
template FlightCondition<double> CalcFlightCondition<double>(const Model<double>&, const double&,
                                                             const StateVector<double>&,
                                                             ConditionDetail);
template FlightCondition<Jet> CalcFlightCondition<Jet>(const Model<Jet>&, const Jet&,
                                                       const StateVector<Jet>&, ConditionDetail);

}  // namespace sixdof
