#pragma once
// An atmosphere from a measured sounding (radiosonde levels: geopotential height, pressure,
// temperature, optionally humidity), blending into the U.S. Standard Atmosphere 1976 above
// its top. SI throughout; the readers of sounding files are in problem/sounding_file.h.
//
// Heights. The levels are at GEOPOTENTIAL heights H (what radiosonde software and the
// University of Wyoming archive report as HGHT). The vehicle's geometric altitude z above the
// reference surface is converted as US 1976 does it (us1976.cc, the standard's eq. 18):
// H = r0 z / (r0 + z), r0 = 6356766 m; g0 = 9.80665 m/s^2. Heights above mean sea level are
// taken as heights above the reference surface (the geoid-ellipsoid separation, tens of
// metres, is ignored, as for the standard atmospheres).
//
// Moist air (ideal-gas mixture of dry air and water vapour, e = vapour pressure):
//   virtual temperature  T_v = T / (1 - (e/p)(1 - eps)), eps = M_w/M_d = 18.01528/28.9644
//                        (Wallace & Hobbs, Atmospheric Science, 2nd ed. 2006, eq. 3.60);
//   density              rho = p / (R_d T_v), R_d = R*/M0 of US 1976 (287.053 J/(kg K));
//   speed of sound       a = sqrt(gamma R_d T_s), gamma = 1.4, with the acoustic ("sonic")
//                        temperature T_s = T (1 + 0.51 q), q = eps e / (p - (1 - eps) e) the
//                        specific humidity (Schotanus, Nieuwstadt & de Bruin 1983,
//                        Boundary-Layer Meteorol. 26, 81-93; Kaimal & Gaynor 1991, ibid.
//                        56, 401-410): the humidity's effect on both R and gamma to first
//                        order in q (T_v would overstate it by 0.05 q relative in a).
//   Dry air (e = 0) gives T_v = T_s = T: the formulas of US 1976 below 80 km exactly.
// No viscosity: AirProperties has none (the aerodynamic models take no Reynolds number).
//
// Between two levels i, i+1 (f = (H - H_i)/(H_{i+1} - H_i)):
//   T, T_v and T_s are linear in H;
//   p is the hydrostatic solution for the linear T_v, ln p = ln p_i + (ln p_{i+1} - ln p_i) w,
//     w = ln(T_v(H)/T_v,i) / ln(T_v,i+1/T_v,i) (w = f for an isothermal layer, i.e. log-linear
//     pressure). This is p = p_i (T_v/T_v,i)^(-k), k = g/(R L) of a layer of lapse rate L, with
//     k fitted so that both levels' pressures are met exactly (the data's own gravity and gas
//     constant); for levels sampled from US 1976 at its layer breakpoints it is the standard's
//     formula, exact to round-off, where log-linear pressure would err by h^2 g L/(8 R T^2)
//     (5.9e-6 at worst at 100 m' spacing to 30 km': tests/unit/environment/sounding_test.cc).
// The profile is continuous in H; its slopes change at the levels.
//
// Below the lowest level: the model ends there (MinAltitudeM; a simulation stops with status
// outside_atmosphere_model). Calc continues the first layer's formulas below it (finite
// values for a step that overshoots, never the model).
//
// Above the highest level H_t, over a blending layer of depth D (geopotential):
//   ln X = ln X_US(z) + (1 - s) ln(X_t / X_US(z_t)),  s = 3u^2 - 2u^3, u = (H - H_t)/D in [0, 1],
// for X = p, rho, T and a, X_t the sounding's top values and X_US the US 1976 ones; above
// H_t + D, US 1976 itself. p, rho, T and a are continuous at H_t (the sounding's values) and
// join US 1976 with continuous slope at H_t + D; the gas law holds throughout (rho = p/(R_d
// T_v) with T_v blended the same way). The blend is not hydrostatic: it is an interpolation
// between two atmospheres. MaxAltitudeM is US 1976's (1000 km).

#include <vector>

#include "sixdof/environment/air_properties.h"

namespace sixdof {

/// Dry-air constants of the sounding model (US 1976's R*, M0 and gamma) and of water vapour.
inline constexpr double kSoundingDryGasConstant = 8314.32 / 28.9644;  ///< R_d, J/(kg K)
inline constexpr double kSoundingGamma = 1.4;
inline constexpr double kSoundingEpsilon = 18.01528 / 28.9644;  ///< M_w / M_d
/// Radius of the geopotential conversion H = r0 z / (r0 + z) (US 1976).
inline constexpr double kSoundingEarthRadiusM = 6356766.0;

/// Saturation vapour pressure over liquid water (Pa) at temperature T (K): Bolton (1980),
/// "The computation of equivalent potential temperature", Mon. Wea. Rev. 108, 1046-1053,
/// eq. (10): e_s = 611.2 exp(17.67 t / (t + 243.5)) Pa, t in deg C (within 0.1 % of the
/// Wexler values from -30 to +35 C). Used at every temperature, over water (radiosonde
/// archives report dew points and relative humidity over water). Below -100 C (e_s < 0.003
/// Pa, negligible against any pressure) it returns 0.
double SaturationVapourPressurePa(double temperature_k);

/// Vapour pressure (Pa) from a dew point (K): e = e_s(T_d).
double VapourPressureFromDewPointPa(double dew_point_k);
/// Vapour pressure (Pa) from relative humidity (%, over water) at temperature T (K).
double VapourPressureFromRelativeHumidityPa(double relative_humidity_pct, double temperature_k);

/// Virtual and acoustic temperatures (K) of moist air (formulas in the header comment).
double VirtualTemperatureK(double temperature_k, double pressure_pa, double vapour_pressure_pa);
double SonicTemperatureK(double temperature_k, double pressure_pa, double vapour_pressure_pa);

/// The levels of a sounding, SI. Preconditions (checked by the problem reader, here only
/// asserted): at least 2 levels, heights strictly increasing, pressures > 0 and strictly
/// decreasing, temperatures > 0, vapour pressures empty (dry) or one per level in [0, p).
struct SoundingLevels {
  std::vector<double> geopotential_height_m;
  std::vector<double> pressure_pa;
  std::vector<double> temperature_k;
  std::vector<double> vapour_pressure_pa;  ///< empty: dry air at every level
};

/// Geometric altitude (m) of a geopotential height (m'), and back (US 1976's r0).
double GeometricFromGeopotentialM(double geopotential_height_m);
double GeopotentialFromGeometricM(double geometric_altitude_m);

class SoundingAtmosphere {
 public:
  SoundingAtmosphere() = default;
  /// blend_depth_m > 0: depth D of the blending layer above the top (geopotential m').
  SoundingAtmosphere(const SoundingLevels& levels, double blend_depth_m);

  /// Air properties at geometric altitude z (m). Differentiable in z (Jet) inside every
  /// layer and the blending layer.
  template <typename T>
  AirProperties<T> Calc(const T& geometric_altitude_m) const;

  bool empty() const { return h_.empty(); }
  double MinAltitudeM() const;  ///< the lowest level's geometric altitude
  double TopAltitudeM() const;  ///< the highest level's geometric altitude
  double BlendDepthM() const { return blend_depth_m_; }

 private:
  template <typename T>
  AirProperties<T> CalcInside(const T& h) const;
  template <typename T>
  AirProperties<T> CalcAbove(const T& z, const T& h) const;

  std::vector<double> h_;    // geopotential heights
  std::vector<double> t_;    // temperature
  std::vector<double> tv_;   // virtual temperature
  std::vector<double> ts_;   // acoustic temperature
  std::vector<double> lnp_;  // ln pressure
  std::vector<double> rate_;   // per layer: T_v,i+1 / T_v,i - 1
  std::vector<double> log_rate_;  // per layer: log1p(rate_), 0 when isothermal
  double blend_depth_m_ = 0.0;
  // ln(X_t / X_US(z_t)) at the top, for X = p, rho, T, a.
  double top_dln_p_ = 0.0, top_dln_rho_ = 0.0, top_dln_t_ = 0.0, top_dln_a_ = 0.0;
};

}  // namespace sixdof
