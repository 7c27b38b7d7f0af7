#include "sixdof/environment/earth.h"

#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {

EarthModel EarthModel::Sphere(double radius_m, double gm_m3ps2, double rotation_rate_radps) {
  EarthModel e;
  e.shape = EarthShape::kSphere;
  e.gravity = GravityModel::kInverseSquare;
  e.rotation_rate_radps = rotation_rate_radps;
  e.gm_m3ps2 = gm_m3ps2;
  e.semi_major_axis_m = radius_m;
  e.flattening = 0.0;
  e.j2 = 0.0;
  return e;
}

EarthModel EarthModel::Wgs84(double rotation_rate_radps) {
  EarthModel e;
  e.rotation_rate_radps = rotation_rate_radps;
  return e;
}

template <typename T>
Vec3<T> EarthModel::CalcGravity(const Vec3<T>& p) const {
  using std::sqrt;
  if (gravity == GravityModel::kNone) return Vec3<T>::Zero();
  const T r2 = p.squaredNorm();
  const T r = sqrt(r2);
  const T mu_over_r3 = T(gm_m3ps2) / (r2 * r);
  if (gravity == GravityModel::kInverseSquare) return -mu_over_r3 * p;
  const T a_over_r_sq = T(semi_major_axis_m * semi_major_axis_m) / r2;
  const T z2_over_r2 = p.z() * p.z() / r2;
  const T k = T(1.5 * j2) * a_over_r_sq;
  const T horizontal = T(1.0) + k * (T(1.0) - T(5.0) * z2_over_r2);
  const T vertical = T(1.0) + k * (T(3.0) - T(5.0) * z2_over_r2);
  return Vec3<T>(-mu_over_r3 * p.x() * horizontal, -mu_over_r3 * p.y() * horizontal,
                 -mu_over_r3 * p.z() * vertical);
}

namespace {

/// R_EN from the sines and cosines of latitude and longitude: columns north, east, down.
template <typename T>
Mat3<T> NedToEarthFixed(const T& sl, const T& cl, const T& so, const T& co) {
  Mat3<T> r;
  r << -sl * co, -so, -cl * co,
       -sl * so,  co, -cl * so,
        cl,     T(0),     -sl;
  return r;
}

/// R_EN and, with `angles`, latitude and longitude, from the unit latitude pair (sl, cl) and the
/// distance rho from the polar axis.
template <typename T>
void SetAxes(const Vec3<T>& p_E, const T& rho, const T& sl, const T& cl, bool angles,
             typename EarthModel::template LocalVertical<T>* out) {
  using std::atan2;
  const bool on_axis = Value(rho) == 0.0;
  const T co = on_axis ? T(1.0) : p_E.x() / rho;
  const T so = on_axis ? T(0.0) : p_E.y() / rho;
  out->R_EN = NedToEarthFixed(sl, cl, so, co);
  if (!angles) return;
  out->position.latitude_rad = atan2(sl, cl);
  if (!on_axis) out->position.longitude_rad = atan2(p_E.y(), p_E.x());
}

/// The geodetic latitude pair and height on the ellipsoid (a, e2 = f (2 - f)): Bowring (1976)
/// on the parametric latitude beta, tan(beta) = (1 - f) tan(latitude), with lengths in units of
/// a (u = rho / a, w = z / a): the latitude pair is (u - e2 cos^3 beta, w + e'^2 (b/a) sin^3 beta),
/// e'^2 b / a = e2 / (1 - f). No pair is normalized inside the iteration, because only a pair's
/// direction is used next: with beta's pair (c, s) of length r, that pair times r^3 is
/// (u r^3 - e2 c^3, w r^3 + e'^2 (b/a) s^3), one square root a pass and no division. Every
/// cosine-side number carries the factor u (c = u c_u, the latitude pair's lat_c = u d), so only
/// u^2 enters: rho's own square root is off the height's path (only R_EN needs it).
template <typename T>
struct EllipsoidPoint {
  T d, lat_s;   ///< the latitude pair is (u d, lat_s)
  T inv;        ///< 1 / its length: cos(latitude) = u d inv, sin(latitude) = lat_s inv
  T altitude_m;
};

template <typename T>
EllipsoidPoint<T> CalcEllipsoidPoint(const EarthModel& earth, const Vec3<T>& p_E, int passes) {
  using std::sqrt;
  const double a = earth.semi_major_axis_m;
  const double e2 = earth.EccentricitySquared();
  const double one_f = 1.0 - earth.flattening;
  const T u2 = (p_E.x() * p_E.x() + p_E.y() * p_E.y()) * T(1.0 / (a * a));
  const T w = p_E.z() * T(1.0 / a);
  EllipsoidPoint<T> out;
  T c_u = T(one_f), s = w;
  for (int i = 0; i < passes; ++i) {
    const T r2 = u2 * c_u * c_u + s * s;
    const T r3 = r2 * sqrt(r2);
    out.d = r3 - T(e2) * u2 * (c_u * c_u * c_u);
    out.lat_s = w * r3 + T(e2 / one_f) * (s * s * s);
    c_u = out.d;
    s = T(one_f) * out.lat_s;
  }
  // With the unit pair (cos, sin) = (u d, lat_s) / sqrt(q), q = u^2 d^2 + lat_s^2, the height
  // valid at all latitudes h = rho cos + z sin - a^2 / N = rho cos + z sin - a sqrt(1 - e2 sin^2)
  //   = (a u^2 d + z lat_s - a sqrt(q - e2 lat_s^2)) / sqrt(q)   (rho u = a u^2):
  // two independent square roots and one division.
  const T q = u2 * out.d * out.d + out.lat_s * out.lat_s;
  out.inv = T(1.0) / sqrt(q);
  out.altitude_m =
      (T(a) * u2 * out.d + p_E.z() * out.lat_s - T(a) * sqrt(q - T(e2) * out.lat_s * out.lat_s)) *
      out.inv;
  return out;
}

}  // namespace

template <typename T>
typename EarthModel::template LocalVertical<T> EarthModel::CalcLocalVertical(
    const Vec3<T>& p_E, VerticalDetail detail) const {
  using std::sqrt;
  const bool axes = detail != VerticalDetail::kHeight;
  const bool angles = detail == VerticalDetail::kAll;
  LocalVertical<T> out;
  out.position.latitude_rad = out.position.longitude_rad = T(0.0) * p_E.z();
  if (!axes) out.R_EN = Mat3<T>::Zero();
  const double a = semi_major_axis_m;
  if (shape == EarthShape::kSphere || flattening == 0.0) {
    const T r = sqrt(p_E.squaredNorm());
    out.position.altitude_m = r - T(a);
    if (axes) {
      const T rho = SafeHypot(p_E.x(), p_E.y());
      SetAxes(p_E, rho, T(p_E.z() / r), T(rho / r), angles, &out);
    }
    return out;
  }
  // One pass for the height alone: at round-off (VerticalDetail::kHeight).
  const EllipsoidPoint<T> e = CalcEllipsoidPoint(*this, p_E, axes ? 2 : 1);
  out.position.altitude_m = e.altitude_m;
  if (!axes) return out;
  const T rho = SafeHypot(p_E.x(), p_E.y());
  SetAxes(p_E, rho, T(e.lat_s * e.inv), T(rho * T(1.0 / a) * e.d * e.inv), angles, &out);
  return out;
}

template <typename T>
Vec3<T> EarthModel::CalcEarthFixed(const GeodeticPosition<T>& g) const {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double e2 = EccentricitySquared();
  const T sl = sin(g.latitude_rad), cl = cos(g.latitude_rad);
  const T n = T(semi_major_axis_m) / sqrt(T(1.0) - T(e2) * sl * sl);
  return Vec3<T>((n + g.altitude_m) * cl * cos(g.longitude_rad),
                 (n + g.altitude_m) * cl * sin(g.longitude_rad),
                 (n * T(1.0 - e2) + g.altitude_m) * sl);
}

template <typename T>
Mat3<T> EarthModel::CalcR_EN(const T& latitude_rad, const T& longitude_rad) {
  using std::cos;
  using std::sin;
  return NedToEarthFixed(sin(latitude_rad), cos(latitude_rad), sin(longitude_rad), cos(longitude_rad));
}

template <typename T>
Mat3<T> EarthModel::CalcR_IE(const T& time_s) const {
  using std::cos;
  using std::sin;
  const T angle = T(rotation_rate_radps) * (time_s - T(epoch_time_s));
  const T c = cos(angle), s = sin(angle);
  Mat3<T> r;
  r << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  return r;
}

#define SIXDOF_INSTANTIATE_EARTH(T)                                                       \
  template Vec3<T> EarthModel::CalcGravity<T>(const Vec3<T>&) const;                      \
  template EarthModel::LocalVertical<T> EarthModel::CalcLocalVertical<T>(const Vec3<T>&, EarthModel::VerticalDetail) const; \
  template Vec3<T> EarthModel::CalcEarthFixed<T>(const GeodeticPosition<T>&) const;       \
  template Mat3<T> EarthModel::CalcR_EN<T>(const T&, const T&);                           \
  template Mat3<T> EarthModel::CalcR_IE<T>(const T&) const;
SIXDOF_INSTANTIATE_EARTH(double)
SIXDOF_INSTANTIATE_EARTH(Jet)

}  // namespace sixdof
