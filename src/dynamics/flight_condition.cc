#include "sixdof/dynamics/flight_condition.h"

#include <cmath>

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
  fc.R_IE = model.earth.CalcR_IE(t);
  fc.p_E = fc.R_IE.transpose() * p_I;
  const auto vertical = model.earth.CalcLocalVertical(fc.p_E, full);
  fc.geodetic = vertical.position;
  fc.R_EN = vertical.R_EN;

  const Vec3<T> omega_I = model.earth.RotationVector().template cast<T>();
  const Vec3<T> v_earth_I = v_I - omega_I.cross(p_I);  // eq 13
  const Mat3<T> R_IN = fc.R_IE * fc.R_EN;
  fc.v_earth_N = R_IN.transpose() * v_earth_I;
  fc.wind_N = model.wind.CalcVelocityNed(fc.geodetic.altitude_m);
  // eq 16; without wind the air-relative velocity does not wait for the geodetic conversion
  const Vec3<T> v_rel_I = model.wind.empty() ? v_earth_I : Vec3<T>(v_earth_I - R_IN * fc.wind_N);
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
  a.w_air_B = a.w_B - fc.R_IB.transpose() * omega_I;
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
