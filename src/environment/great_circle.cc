#include "sixdof/environment/great_circle.h"

#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
T GreatCircleDistance(const T& latitude1_rad, const T& latitude2_rad,
                      const T& longitude_difference_rad, double radius_m) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T sp = sin(T(0.5) * (latitude2_rad - latitude1_rad));
  const T sl = sin(T(0.5) * longitude_difference_rad);
  const T a = sp * sp + cos(latitude1_rad) * cos(latitude2_rad) * sl * sl;
  if (Value(a) == 0.0) return T(0.0) * a;
  return T(2.0 * radius_m) * atan2(sqrt(a), sqrt(T(1.0) - a));
}

template <typename T>
T GreatCircleBearing(const T& latitude1_rad, const T& latitude2_rad,
                     const T& longitude_difference_rad) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const T& p1 = latitude1_rad;
  const T& p2 = latitude2_rad;
  const T& dl = longitude_difference_rad;
  return atan2(sin(dl) * cos(p2), cos(p1) * sin(p2) - sin(p1) * cos(p2) * cos(dl));
}

template double GreatCircleDistance<double>(const double&, const double&, const double&, double);
template Jet GreatCircleDistance<Jet>(const Jet&, const Jet&, const Jet&, double);
template double GreatCircleBearing<double>(const double&, const double&, const double&);
template Jet GreatCircleBearing<Jet>(const Jet&, const Jet&, const Jet&);

}  // namespace sixdof
