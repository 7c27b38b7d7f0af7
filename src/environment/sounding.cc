// An atmosphere from sounding levels, blending into US 1976 above the top (sounding.h has the
// formulas and their sources), templated on the scalar type.

#include "sixdof/environment/sounding.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "sixdof/core/scalar.h"
#include "sixdof/environment/us1976.h"

namespace sixdof {
namespace {

constexpr double kR0 = kSoundingEarthRadiusM;
constexpr double kRd = kSoundingDryGasConstant;
constexpr double kCelsiusOffsetK = 273.15;
/// Below this temperature the saturation vapour pressure is taken as 0 (it is < 0.003 Pa).
constexpr double kDryBelowK = kCelsiusOffsetK - 100.0;
/// Coefficient of the specific humidity in the acoustic temperature (Schotanus et al. 1983).
constexpr double kSonicHumidityCoefficient = 0.51;

}  // namespace

double SaturationVapourPressurePa(double temperature_k) {
  if (!(temperature_k >= kDryBelowK)) return 0.0;
  const double t = temperature_k - kCelsiusOffsetK;
  return 611.2 * std::exp(17.67 * t / (t + 243.5));  // Bolton (1980) eq. 10
}

double VapourPressureFromDewPointPa(double dew_point_k) {
  return SaturationVapourPressurePa(dew_point_k);
}

double VapourPressureFromRelativeHumidityPa(double relative_humidity_pct, double temperature_k) {
  return 0.01 * relative_humidity_pct * SaturationVapourPressurePa(temperature_k);
}

double VirtualTemperatureK(double temperature_k, double pressure_pa, double vapour_pressure_pa) {
  return temperature_k / (1.0 - (vapour_pressure_pa / pressure_pa) * (1.0 - kSoundingEpsilon));
}

double SonicTemperatureK(double temperature_k, double pressure_pa, double vapour_pressure_pa) {
  const double q = kSoundingEpsilon * vapour_pressure_pa /
                   (pressure_pa - (1.0 - kSoundingEpsilon) * vapour_pressure_pa);
  return temperature_k * (1.0 + kSonicHumidityCoefficient * q);
}

double GeometricFromGeopotentialM(double geopotential_height_m) {
  return kR0 * geopotential_height_m / (kR0 - geopotential_height_m);
}

double GeopotentialFromGeometricM(double geometric_altitude_m) {
  return kR0 * geometric_altitude_m / (kR0 + geometric_altitude_m);
}

SoundingAtmosphere::SoundingAtmosphere(const SoundingLevels& levels, double blend_depth_m)
    : h_(levels.geopotential_height_m), t_(levels.temperature_k), blend_depth_m_(blend_depth_m) {
  const std::size_t n = h_.size();
  const std::vector<double>& p = levels.pressure_pa;
  const std::vector<double>& e = levels.vapour_pressure_pa;
  // Broken invariants (the problem validator checks them for every spec it builds from).
  if (n < 2 || p.size() != n || t_.size() != n || (!e.empty() && e.size() != n) ||
      !(blend_depth_m > 0.0)) {
    std::abort();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double vapour = e.empty() ? 0.0 : e[i];
    if (!(p[i] > 0.0 && t_[i] > 0.0 && vapour >= 0.0 && vapour < p[i]) ||
        (i > 0 && !(h_[i] > h_[i - 1]))) {
      std::abort();
    }
    tv_.push_back(VirtualTemperatureK(t_[i], p[i], vapour));
    ts_.push_back(SonicTemperatureK(t_[i], p[i], vapour));
    lnp_.push_back(std::log(p[i]));
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    rate_.push_back(tv_[i + 1] / tv_[i] - 1.0);
    log_rate_.push_back(std::log1p(rate_.back()));
  }
  const AirProperties<double> top = CalcInside(h_.back());
  const AirProperties<double> standard = CalcUs1976(TopAltitudeM());
  top_dln_p_ = std::log(top.pressure_pa / standard.pressure_pa);
  top_dln_rho_ = std::log(top.density_kgpm3 / standard.density_kgpm3);
  top_dln_t_ = std::log(top.temperature_k / standard.temperature_k);
  top_dln_a_ = std::log(top.speed_of_sound_mps / standard.speed_of_sound_mps);
}

double SoundingAtmosphere::MinAltitudeM() const { return GeometricFromGeopotentialM(h_.front()); }

double SoundingAtmosphere::TopAltitudeM() const { return GeometricFromGeopotentialM(h_.back()); }

template <typename T>
AirProperties<T> SoundingAtmosphere::CalcInside(const T& h) const {
  using std::exp;
  using std::log1p;
  using std::sqrt;
  // The layer [h_i, h_i+1] holding h; below the lowest level the first, at the top the last.
  const auto upper = std::upper_bound(h_.begin() + 1, h_.end() - 1, Value(h));
  const std::size_t i = static_cast<std::size_t>(upper - h_.begin()) - 1;
  const T f = (h - h_[i]) / (h_[i + 1] - h_[i]);
  const T tv = tv_[i] + f * (tv_[i + 1] - tv_[i]);
  // Hydrostatic weight of the linear T_v: ln(T_v/T_v,i) / ln(T_v,i+1/T_v,i); f if isothermal.
  const T w = rate_[i] == 0.0 ? f : log1p(f * rate_[i]) / log_rate_[i];
  AirProperties<T> air;
  air.temperature_k = t_[i] + f * (t_[i + 1] - t_[i]);
  air.pressure_pa = exp(lnp_[i] + (lnp_[i + 1] - lnp_[i]) * w);
  air.density_kgpm3 = air.pressure_pa / (kRd * tv);
  air.speed_of_sound_mps = sqrt((kSoundingGamma * kRd) * (ts_[i] + f * (ts_[i + 1] - ts_[i])));
  return air;
}

template <typename T>
AirProperties<T> SoundingAtmosphere::CalcAbove(const T& z, const T& h) const {
  using std::exp;
  AirProperties<T> air = CalcUs1976(z);
  const T u = (h - h_.back()) / blend_depth_m_;
  if (Value(u) >= 1.0) return air;
  const T remaining = T(1.0) - u * u * (3.0 - 2.0 * u);  // 1 - s, smoothstep s
  air.pressure_pa = air.pressure_pa * exp(remaining * top_dln_p_);
  air.density_kgpm3 = air.density_kgpm3 * exp(remaining * top_dln_rho_);
  air.temperature_k = air.temperature_k * exp(remaining * top_dln_t_);
  air.speed_of_sound_mps = air.speed_of_sound_mps * exp(remaining * top_dln_a_);
  return air;
}

template <typename T>
AirProperties<T> SoundingAtmosphere::Calc(const T& geometric_altitude_m) const {
  const T h = kR0 * geometric_altitude_m / (kR0 + geometric_altitude_m);
  if (Value(h) <= h_.back()) return CalcInside(h);
  return CalcAbove(geometric_altitude_m, h);
}

template AirProperties<double> SoundingAtmosphere::Calc<double>(const double&) const;
template AirProperties<Jet> SoundingAtmosphere::Calc<Jet>(const Jet&) const;

}  // namespace sixdof
