#include "sixdof/montecarlo/dispersion_ellipse.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sixdof/montecarlo/statistics.h"

namespace sixdof {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846264338328;
constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934;
constexpr double kSqrt1_2 = 0.707106781186547524400844362105;

struct Principal {
  double lambda1;  // >= lambda2
  double lambda2;
  double theta;  // major axis angle from north toward east, rad
};

Principal PrincipalAxes(const Covariance2& c) {
  const double m = 0.5 * (c.nn + c.ee);
  const double d = std::hypot(0.5 * (c.nn - c.ee), c.ne);
  return {m + d, std::max(0.0, m - d), 0.5 * std::atan2(2.0 * c.ne, c.nn - c.ee)};
}

/// Adaptive Simpson on [a, b] with f(a), f(m), f(b) and the whole-interval estimate given.
template <typename F>
double AdaptiveSimpson(const F& f, double a, double b, double fa, double fm, double fb,
                       double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double lm = 0.5 * (a + m);
  const double rm = 0.5 * (m + b);
  const double flm = f(lm);
  const double frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (depth <= 0 || std::fabs(delta) <= 15.0 * tol) return left + right + delta / 15.0;
  return AdaptiveSimpson(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         AdaptiveSimpson(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

}  // namespace

double EllipseProbability(double k) { return -std::expm1(-0.5 * k * k); }

Ellipse EllipseFromCovariance(const Covariance2& cov, double k) {
  const Principal p = PrincipalAxes(cov);
  double az = p.theta * 180.0 / kPi;
  if (az < 0.0) az += 180.0;
  if (az >= 180.0) az -= 180.0;
  return {k, k * std::sqrt(p.lambda1), k * std::sqrt(p.lambda2), az, EllipseProbability(k)};
}

double CircleProbability(const Covariance2& cov, double r) {
  const Principal p = PrincipalAxes(cov);
  if (std::isnan(r) || std::isnan(p.lambda1)) return kNaN;
  if (r <= 0.0) return 0.0;
  const double s1 = std::sqrt(p.lambda1);
  const double s2 = std::sqrt(p.lambda2);
  if (s1 == 0.0) return 1.0;
  if (s2 == 0.0) return std::erf(r / s1 * kSqrt1_2);
  const auto f = [&](double phi) {
    const double x = r * std::sin(phi) / s1;
    const double w = r * std::cos(phi);
    return w / s1 * kInvSqrt2Pi * std::exp(-0.5 * x * x) * std::erf(w / s2 * kSqrt1_2);
  };
  // Eight panels first, so that the narrow feature near phi = pi/2 (width ~ sigma_2 / r) is
  // not skipped by an early acceptance.
  double sum = 0.0;
  const int panels = 8;
  const double h = 0.5 * kPi / panels;
  for (int i = 0; i < panels; ++i) {
    const double a = i * h;
    const double b = a + h;
    const double fa = f(a);
    const double fm = f(a + 0.5 * h);
    const double fb = f(b);
    sum += AdaptiveSimpson(f, a, b, fa, fm, fb, h / 6.0 * (fa + 4.0 * fm + fb), 5e-16, 40);
  }
  return std::min(1.0, 2.0 * sum);
}

double CepFromCovariance(const Covariance2& cov) {
  const Principal p = PrincipalAxes(cov);
  if (std::isnan(p.lambda1)) return kNaN;
  const double s1 = std::sqrt(p.lambda1);
  if (s1 == 0.0) return 0.0;
  // Illinois (modified regula falsi) on g(r) = P(r) - 1/2, bracketed by [0, 1.2 sigma_1]
  // (the circular value 1.1774 sigma_1 is the largest possible CEP).
  double lo = 0.0;
  double hi = 1.2 * s1;
  double glo = -0.5;
  double ghi = CircleProbability(cov, hi) - 0.5;
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    double r = hi - ghi * (hi - lo) / (ghi - glo);
    if (!(r > lo && r < hi)) r = 0.5 * (lo + hi);
    const double g = CircleProbability(cov, r) - 0.5;
    if (g == 0.0) return r;
    if (g < 0.0) {
      lo = r;
      glo = g;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = r;
      ghi = g;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
    if (std::fabs(g) < 1e-16) break;
  }
  return std::fabs(glo) < std::fabs(ghi) ? lo : hi;
}

PointDispersion Disperse2D(std::span<const double> north, std::span<const double> east) {
  PointDispersion d;
  d.n = north.size();
  const Covariance2 nan_cov{kNaN, kNaN, kNaN};
  d.covariance = nan_cov;
  d.mean = {kNaN, kNaN};
  d.cep_empirical_m = d.cep_normal_m = kNaN;
  for (std::size_t i = 0; i < 3; ++i)
    d.ellipses[i] = EllipseFromCovariance(nan_cov, static_cast<double>(i + 1));
  if (north.size() != east.size() || north.empty()) return d;
  const double n = static_cast<double>(d.n);
  double sn = 0.0;
  double se = 0.0;
  for (std::size_t i = 0; i < d.n; ++i) {
    sn += north[i];
    se += east[i];
  }
  d.mean = {sn / n, se / n};
  std::vector<double> radius(d.n);
  double cnn = 0.0;
  double cne = 0.0;
  double cee = 0.0;
  for (std::size_t i = 0; i < d.n; ++i) {
    const double dn = north[i] - d.mean.north_m;
    const double de = east[i] - d.mean.east_m;
    cnn += dn * dn;
    cne += dn * de;
    cee += de * de;
    radius[i] = std::hypot(dn, de);
  }
  std::sort(radius.begin(), radius.end());
  d.cep_empirical_m = Percentile(radius, 0.5);
  if (d.n < 2) return d;
  d.covariance = {cnn / (n - 1.0), cne / (n - 1.0), cee / (n - 1.0)};
  for (std::size_t i = 0; i < 3; ++i)
    d.ellipses[i] = EllipseFromCovariance(d.covariance, static_cast<double>(i + 1));
  d.cep_normal_m = CepFromCovariance(d.covariance);
  return d;
}

std::vector<NorthEast> EllipseOutline(const NorthEast& center, const Ellipse& e,
                                      std::size_t points) {
  std::vector<NorthEast> out;
  if (points < 2) return out;
  out.reserve(points);
  const double az = e.azimuth_deg * kPi / 180.0;
  const double ca = std::cos(az);
  const double sa = std::sin(az);
  for (std::size_t i = 0; i + 1 < points; ++i) {
    const double t = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(points - 1);
    const double u = e.semi_major_m * std::cos(t);
    const double v = e.semi_minor_m * std::sin(t);
    out.push_back({center.north_m + u * ca - v * sa, center.east_m + u * sa + v * ca});
  }
  out.push_back(out.front());
  return out;
}

}  // namespace sixdof
