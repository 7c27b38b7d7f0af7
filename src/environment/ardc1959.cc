// ARDC Model Atmosphere 1959 (AFCRC-TR-59-267), templated on the scalar type.
//
// Seven layers in geopotential altitude H up to 105 km', T_M linear in H, evaluated in
// closed form. The base temperatures and pressures of the layers are propagated from the
// sea-level values with the same formulas once (first use), so the profile is continuous at
// every boundary by construction. See the header for the constants, the range and what
// happens outside it.

#include "sixdof/environment/ardc1959.h"

#include <array>
#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {
namespace {

constexpr double kR0 = kArdc1959EarthRadiusM;   // m
constexpr double kG0 = kArdc1959G0Mps2;         // m/s^2
constexpr double kT0 = kArdc1959SeaLevelTemperatureK;
constexpr double kP0 = kArdc1959SeaLevelPressurePa;
// Fitted to the published values (header): not stated in any public source we found.
constexpr double kM0 = 28.966;      // kg/kmol
constexpr double kRStar = 8314.39;  // J/(kmol K)
constexpr double kGamma = 1.4;
constexpr double kGmr = kG0 * kM0 / kRStar;  // K per geopotential metre

constexpr int kLayerCount = 7;
constexpr std::array<double, kLayerCount> kLayerBaseH = {0.0,     11000.0, 25000.0, 47000.0,
                                                       53000.0, 79000.0, 90000.0};
constexpr std::array<double, kLayerCount> kLayerLapse = {-6.5e-3, 0.0,     3.0e-3, 0.0,
                                                       -4.5e-3, 0.0,     4.0e-3};

struct Layers {
  std::array<double, kLayerCount> base_t;    // T_M at the layer base, K
  std::array<double, kLayerCount> inv_base_t;  // 1 / base_t
  std::array<double, kLayerCount> base_p;    // pressure at the layer base, Pa
  std::array<double, kLayerCount> exponent;  // g0 M0 / (R* L) for the gradient layers
};

Layers MakeLayers() {
  Layers out{};
  out.base_t[0] = kT0;
  out.base_p[0] = kP0;
  for (int b = 0; b < kLayerCount; ++b) {
    const double lapse = kLayerLapse[b];
    out.exponent[b] = lapse != 0.0 ? kGmr / lapse : 0.0;
    out.inv_base_t[b] = 1.0 / out.base_t[b];
    if (b + 1 == kLayerCount) break;
    const double dh = kLayerBaseH[b + 1] - kLayerBaseH[b];
    out.base_t[b + 1] = out.base_t[b] + lapse * dh;
    out.base_p[b + 1] = lapse != 0.0
                            ? out.base_p[b] * std::pow(out.base_t[b] / out.base_t[b + 1],
                                                       out.exponent[b])
                            : out.base_p[b] * std::exp(-kGmr * dh / out.base_t[b]);
  }
  return out;
}

// Built by the first call (thread-safe, C++11), not before main: a build at static
// initialization saved nothing, since every call still passes the function-local static's guard.
const Layers& GetLayers() {
  static const Layers layers = MakeLayers();
  return layers;
}

template <typename T>
struct State {
  T t_m;  // molecular-scale temperature, K
  T p;    // pressure, Pa
};

// T_M and p at geometric altitude z. Below the first base the first layer continues, above
// 105 km' the last one (documented in the header: outside the model's range).
//
// Every division is written as a product with a reciprocal whose value part is computed as
// for double: Ceres' Jet divides by multiplying with the reciprocal, so a plain quotient
// would make the Jet's value part differ from the double result by a few ulps. This way
// CalcArdc1959<Jet>(z).x.a == CalcArdc1959<double>(z).x bit for bit.
template <typename T>
State<T> CalcState(const T& z) {
  using std::exp;
  using std::pow;
  const Layers& layers = GetLayers();
  const T h = (kR0 * z) * (1.0 / (kR0 + z));
  const double hv = Value(h);
  int b = kLayerCount - 1;
  while (b > 0 && hv < kLayerBaseH[b]) --b;

  const double lapse = kLayerLapse[b];
  const T dh = h - kLayerBaseH[b];
  State<T> s;
  if (lapse != 0.0) {
    s.t_m = layers.base_t[b] + lapse * dh;
    s.p = layers.base_p[b] * pow(s.t_m * layers.inv_base_t[b], -layers.exponent[b]);
  } else {
    s.t_m = T(layers.base_t[b]);
    s.p = layers.base_p[b] * exp((-kGmr * layers.inv_base_t[b]) * dh);
  }
  return s;
}

}  // namespace

template <typename T>
AirProperties<T> CalcArdc1959(const T& geometric_altitude_m) {
  using std::sqrt;
  const State<T> s = CalcState(geometric_altitude_m);
  AirProperties<T> out;
  out.temperature_k = s.t_m;
  out.pressure_pa = s.p;
  out.density_kgpm3 = (s.p * (kM0 / kRStar)) * (1.0 / s.t_m);
  out.speed_of_sound_mps = sqrt((kGamma * kRStar / kM0) * s.t_m);
  return out;
}

template <typename T>
Ardc1959Ratios<T> CalcArdc1959Ratios(const T& geometric_altitude_m) {
  using std::sqrt;
  const State<T> s = CalcState(geometric_altitude_m);
  const T radius_ratio = kR0 * (1.0 / (kR0 + geometric_altitude_m));
  Ardc1959Ratios<T> out;
  out.pressure = s.p * (1.0 / kP0);
  out.temperature = s.t_m * (1.0 / kT0);
  out.density = out.pressure * (1.0 / out.temperature);
  out.speed_of_sound = sqrt(out.temperature);
  out.gravity = radius_ratio * radius_ratio;
  return out;
}

template AirProperties<double> CalcArdc1959<double>(const double&);
template AirProperties<Jet> CalcArdc1959<Jet>(const Jet&);
SIXDOF_INSTANTIATE_STRUCT(Ardc1959Ratios);
template Ardc1959Ratios<double> CalcArdc1959Ratios<double>(const double&);
template Ardc1959Ratios<Jet> CalcArdc1959Ratios<Jet>(const Jet&);

}  // namespace sixdof
