// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Part 1), templated on the scalar type.
//
// Below 86 km: the seven-layer model in geopotential altitude H, evaluated in closed form.
// The base temperatures and pressures of the layers are computed from the defining constants
// once (first use), not copied from the printed tables.
//
// 86 km to 1000 km: the kinetic temperature comes from the standard's four closed-form
// segments in geometric altitude Z. Pressure and density come from the number densities of
// N2, O, O2, Ar, He and H, which the standard defines by first-order diffusion equations
// (molecular and eddy diffusion, thermal diffusion, the vertical-flow terms of Table 7, the
// hydrogen flux). Those are integrated on the first call above 86 km (never before main, nor
// in a run that stays below 86 km), with classical fourth-order Runge-Kutta, one step from
// each grid node to the next, and ln(p), ln(rho) and their exact Z-derivatives (from the same
// equations) are stored at the nodes: 50 m apart below 150 km, 250 m to 500 km and 500 m
// above (about 3700 steps, 2 ms). A call evaluates a cubic Hermite interpolant of ln(p) and
// ln(rho): C1 in Z, so Jet derivatives are continuous. Checked against 2.5 m steps (which
// agree with 5 m steps to 2.5e-12): the integration is converged to 9e-11 and the
// interpolation to 1.5e-9 (relative). A step that starts or ends on a break of T(Z) (91,
// 110 km) evaluates T there on the step's own side; evaluating the lower side's 239.99973 K
// at the 110 km start made the integration first order (2e-9 at 10 m steps, before).
//
// The grid is split where the equations themselves are not smooth, so no interpolation cell
// straddles a kink or a step: 100 km (the mean molecular weight in the N2 equation and in the
// eddy terms switches from M0 to the background gas' mean weight), 110 km (the standard's
// rounded ellipse constants end at 239.99973 K, the linear segment starts at 240 K), 150 km
// (hydrogen starts, a 7e-6 step in p), 500 km (the hydrogen flux term ends).
//
// Speed of sound: below 86 km the standard's a = sqrt(gamma R* T_M / M0). Above 86 km the
// standard does not define one; we return sqrt(gamma p / rho) = sqrt(gamma R* T / M) with
// gamma = 1.4, continuous with the lower definition at 86 km.

#include "sixdof/environment/us1976.h"

#include <array>
#include <cmath>
#include <cstddef>

#include "sixdof/core/scalar.h"
#include "environment/us1976_constants.h"
#include "environment/us1976_upper.h"

namespace sixdof {

constinit const double kUs1976MaxAltitudeM = 1000000.0;

namespace {

using namespace us1976;

// ---------------------------------------------------------------------------------------
// Below 86 km.
// ---------------------------------------------------------------------------------------
struct LowerLayers {
  std::array<double, kLayerCount> base_t;  // T_M at the layer base, K
  std::array<double, kLayerCount> base_p;  // pressure at the layer base, Pa
  std::array<double, kLayerCount> exponent;  // g0 M0 / (R* L) for the gradient layers
};

LowerLayers MakeLowerLayers() {
  LowerLayers out{};
  out.base_t[0] = kT0;
  out.base_p[0] = kP0;
  for (int b = 0; b < kLayerCount; ++b) {
    const double lapse = kLayerLapse[b];
    out.exponent[b] = lapse != 0.0 ? kGmr / lapse : 0.0;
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

const LowerLayers& Lower() {
  static const LowerLayers layers = MakeLowerLayers();
  return layers;
}

template <typename T>
AirProperties<T> CalcLower(const T& z) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  const LowerLayers& layers = Lower();
  const T h = kR0 * z / (kR0 + z);
  const double hv = Value(h);
  int b = kLayerCount - 1;
  while (b > 0 && hv < kLayerBaseH[b]) --b;

  const double lapse = kLayerLapse[b];
  const T dh = h - kLayerBaseH[b];
  T t_m;
  T p;
  if (lapse != 0.0) {
    t_m = layers.base_t[b] + lapse * dh;
    p = layers.base_p[b] * pow(t_m / layers.base_t[b], -layers.exponent[b]);
  } else {
    t_m = T(layers.base_t[b]);
    p = layers.base_p[b] * exp(-kGmr * dh / layers.base_t[b]);
  }

  // Kinetic temperature: T = T_M M/M0, M/M0 interpolated linearly in Z between Table 8 nodes.
  T t_kin = t_m;
  const double zv = Value(z);
  if (zv > kRatioZ0) {
    const int last = static_cast<int>(kMolecularWeightRatio.size()) - 1;
    int k = static_cast<int>((zv - kRatioZ0) / kRatioDz);
    if (k > last - 1) k = last - 1;
    const double r0 = kMolecularWeightRatio[k];
    const double r1 = kMolecularWeightRatio[k + 1];
    const T frac = (z - (kRatioZ0 + k * kRatioDz)) / kRatioDz;
    t_kin = t_m * (r0 + (r1 - r0) * frac);
  }

  AirProperties<T> out;
  out.temperature_k = t_kin;
  out.pressure_pa = p;
  out.density_kgpm3 = p * (kM0 / kRStar) / t_m;
  out.speed_of_sound_mps = sqrt((kGamma * kRStar / kM0) * t_m);
  return out;
}

}  // namespace

template <typename T>
AirProperties<T> CalcUs1976(const T& geometric_altitude_m) {
  if (Value(geometric_altitude_m) <= kZ7) return CalcLower(geometric_altitude_m);
  return us1976::CalcUpper(geometric_altitude_m);
}

template AirProperties<double> CalcUs1976<double>(const double&);
template AirProperties<Jet> CalcUs1976<Jet>(const Jet&);

}  // namespace sixdof

