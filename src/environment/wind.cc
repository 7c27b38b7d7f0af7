#include "sixdof/environment/wind.h"

#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {

WindModel WindModel::FromSpeedAndAzimuth(double speed_mps, double from_azimuth_rad) {
  // Blowing FROM azimuth A means moving toward A + 180 deg: components -V cos A, -V sin A.
  return Constant(-speed_mps * std::cos(from_azimuth_rad), -speed_mps * std::sin(from_azimuth_rad));
}

WindModel WindModel::Constant(double north_mps, double east_mps) {
  WindModel w;
  w.first = LinearTable1D({0.0, 1.0}, {north_mps, north_mps});
  w.second = LinearTable1D({0.0, 1.0}, {east_mps, east_mps});
  return w;
}

template <typename T>
Vec3<T> WindModel::CalcVelocityNed(const T& altitude_m) const {
  using std::cos;
  using std::sin;
  if (empty()) return Vec3<T>::Zero();
  T h = altitude_m;
  if (hold_outside) {  // the end value (no derivative) outside the breakpoints
    const std::vector<double>& x = first.breakpoints();
    if (Value(h) < x.front()) h = T(x.front());
    if (Value(h) > x.back()) h = T(x.back());
  }
  const T a = first.Evaluate(h);
  const T b = second.Evaluate(h);
  if (!speed_azimuth) return Vec3<T>(a, b, T(0.0));
  // Blowing FROM azimuth A_W: the air moves toward A_W + 180 deg (report eq 16 adds
  // V_W cos A_W to the vehicle's north velocity relative to the Earth).
  return Vec3<T>(-a * cos(b), -a * sin(b), T(0.0));
}

template Vec3<double> WindModel::CalcVelocityNed<double>(const double&) const;
template Vec3<Jet> WindModel::CalcVelocityNed<Jet>(const Jet&) const;

}  // namespace sixdof
