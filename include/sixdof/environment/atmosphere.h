#pragma once
// The atmosphere seen by the vehicle: a standard model (U.S. 1976, or ARDC 1959 as the report
// uses, reference 4), a constant one, or a measured sounding blending into U.S. 1976 above
// its top (environment/sounding.h), times
// the report's density deviation, rho = rho_A (1 + D(h)) (eq 21). The air co-rotates with
// the Earth; winds are separate (environment/wind.h).

#include <memory>

#include "sixdof/environment/air_properties.h"
#include "sixdof/environment/sounding.h"
#include "sixdof/math/linear_table_1d.h"

namespace sixdof {

enum class AtmosphereKind { kUs1976, kArdc1959, kConstant, kSounding };

struct AtmosphereModel {
  AtmosphereKind kind = AtmosphereKind::kUs1976;
  AirProperties<double> constant{1.225, 101325.0, 288.15, 340.294};  ///< kind = kConstant
  std::shared_ptr<const SoundingAtmosphere> sounding;  ///< kind = kSounding
  LinearTable1D density_deviation;  ///< D(h); empty means D = 0

  /// Air properties at height h (m) above the reference surface.
  template <typename T>
  AirProperties<T> Calc(const T& altitude_m) const;

  /// Heights outside [MinAltitude, MaxAltitude] are outside the model: a simulation stops
  /// there with status outside_atmosphere_model (never extrapolates silently).
  double MinAltitudeM() const;
  double MaxAltitudeM() const;
};

}  // namespace sixdof
