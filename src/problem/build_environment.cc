// The atmosphere and wind models of a problem (build_environment.h).

#include "problem/build_environment.h"

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "sixdof/core/units.h"

namespace sixdof {
namespace {

/// The sounding's winds as north and east components between its wind levels, held outside.
WindModel BuildSoundingWind(const SoundingSpec& s) {
  std::vector<double> z, north, east;
  for (std::size_t i = 0; i < s.wind_speed_mps.size(); ++i) {
    const double from = s.wind_direction_deg[i] * units::kDegToRad;
    z.push_back(GeometricFromGeopotentialM(s.wind_geopotential_height_m[i]));
    north.push_back(-s.wind_speed_mps[i] * std::cos(from));  // blowing toward from + 180 deg
    east.push_back(-s.wind_speed_mps[i] * std::sin(from));
  }
  if (z.size() == 1) {  // one wind everywhere
    z.push_back(z.front() + 1.0);
    north.push_back(north.front());
    east.push_back(east.front());
  }
  WindModel wind;
  wind.first = LinearTable1D(z, north);
  wind.second = LinearTable1D(std::move(z), east);
  wind.hold_outside = true;
  return wind;
}

}  // namespace

AtmosphereModel BuildAtmosphere(const AtmosphereSpec& a) {
  AtmosphereModel atmosphere;
  if (a.density_deviation) {
    const TableSpec& d = *a.density_deviation;
    if (d.constant) {
      atmosphere.density_deviation = LinearTable1D({0.0, 1.0}, {*d.constant * d.scale, *d.constant * d.scale});
    } else {
      std::vector<double> values = d.values;
      for (double& v : values) v *= d.scale;
      atmosphere.density_deviation = LinearTable1D(d.axes.front(), values);
    }
  }
  if (a.model == "ardc1959") atmosphere.kind = AtmosphereKind::kArdc1959;
  if (a.model == "sounding" && a.sounding) {
    const SoundingSpec& s = *a.sounding;
    atmosphere.kind = AtmosphereKind::kSounding;
    atmosphere.sounding = std::make_shared<const SoundingAtmosphere>(
        SoundingLevels{s.geopotential_height_m, s.pressure_pa, s.temperature_k,
                       s.vapour_pressure_pa},
        s.blend_depth_m);
  }
  if (a.model == "constant") {
    atmosphere.kind = AtmosphereKind::kConstant;
    atmosphere.constant = {a.density_kgpm3, a.pressure_pa, a.temperature_k, a.speed_of_sound_mps};
  }
  return atmosphere;
}

WindModel BuildWind(const WindSpec& w, const AtmosphereSpec& a) {
  if (w.model == "sounding" && a.sounding && !a.sounding->wind_speed_mps.empty()) {
    return BuildSoundingWind(*a.sounding);
  }
  if (w.model == "constant") {
    if (w.speed_mps) {
      return WindModel::FromSpeedAndAzimuth(*w.speed_mps,
                                            w.from_azimuth_deg.value_or(0.0) * units::kDegToRad);
    }
    return WindModel::Constant(w.north_mps.value_or(0.0), w.east_mps.value_or(0.0));
  }
  WindModel wind;
  if (w.model != "table") return wind;
  if (!w.speed_mps_table.empty()) {
    std::vector<double> azimuth_rad;
    for (double deg : w.from_azimuth_deg_table) azimuth_rad.push_back(deg * units::kDegToRad);
    wind.speed_azimuth = true;
    wind.first = LinearTable1D(w.altitude_m, w.speed_mps_table);
    wind.second = LinearTable1D(w.altitude_m, azimuth_rad);
  } else {
    wind.first = LinearTable1D(w.altitude_m, w.north_mps_table);
    wind.second = LinearTable1D(w.altitude_m, w.east_mps_table);
  }
  return wind;
}

}  // namespace sixdof
