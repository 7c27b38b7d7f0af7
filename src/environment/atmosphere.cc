#include "sixdof/environment/atmosphere.h"

#include <limits>

#include "sixdof/core/scalar.h"
#include "sixdof/environment/ardc1959.h"
#include "sixdof/environment/us1976.h"

namespace sixdof {

template <typename T>
AirProperties<T> AtmosphereModel::Calc(const T& altitude_m) const {
  AirProperties<T> air;
  if (kind == AtmosphereKind::kConstant) {
    air = {T(constant.density_kgpm3), T(constant.pressure_pa), T(constant.temperature_k),
           T(constant.speed_of_sound_mps)};
  } else if (kind == AtmosphereKind::kSounding) {
    air = sounding->Calc(altitude_m);
  } else if (kind == AtmosphereKind::kArdc1959) {
    air = CalcArdc1959(altitude_m);
  } else {
    air = CalcUs1976(altitude_m);
  }
  if (!density_deviation.empty()) {
    air.density_kgpm3 = air.density_kgpm3 * (T(1.0) + density_deviation.Evaluate(altitude_m));
  }
  return air;
}

double AtmosphereModel::MinAltitudeM() const {
  switch (kind) {
    case AtmosphereKind::kConstant: return -std::numeric_limits<double>::infinity();
    case AtmosphereKind::kArdc1959: return kArdc1959MinAltitudeM;
    case AtmosphereKind::kSounding: return sounding->MinAltitudeM();  // the lowest level
    case AtmosphereKind::kUs1976: break;
  }
  return kUs1976MinAltitudeM;
}

double AtmosphereModel::MaxAltitudeM() const {
  switch (kind) {
    case AtmosphereKind::kConstant: return std::numeric_limits<double>::infinity();
    case AtmosphereKind::kArdc1959: return kArdc1959MaxAltitudeM;  // 105 km' (its definition)
    case AtmosphereKind::kSounding: break;  // US 1976 above the blending layer
    case AtmosphereKind::kUs1976: break;
  }
  return kUs1976MaxAltitudeM;
}

template AirProperties<double> AtmosphereModel::Calc<double>(const double&) const;
template AirProperties<Jet> AtmosphereModel::Calc<Jet>(const Jet&) const;

}  // namespace sixdof
