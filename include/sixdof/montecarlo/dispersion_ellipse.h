#pragma once
// Two-dimensional dispersion of points in the launch site's north/east plane: mean point,
// sample covariance, k-sigma ellipses and circular error probable (CEP). The ellipse and CEP
// functions take a covariance, so the Monte Carlo (sample covariance) and the linear
// covariance analysis (J Sigma J^T) report them the same way. Plain double code.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace sixdof {

/// A symmetric 2x2 covariance of (north, east), m^2.
struct Covariance2 {
  double nn = 0.0;  ///< var(north)
  double ne = 0.0;  ///< cov(north, east)
  double ee = 0.0;  ///< var(east)
};

struct NorthEast {
  double north_m = 0.0;
  double east_m = 0.0;
};

/// The k-sigma ellipse: the contour at Mahalanobis distance k,
/// d^2 = [dn de] C^-1 [dn de]^T = k^2, of a covariance C.
struct Ellipse {
  double k = 0.0;
  double semi_major_m = 0.0;  ///< k sqrt(lambda_1), lambda_1 >= lambda_2 the eigenvalues of C
  double semi_minor_m = 0.0;  ///< k sqrt(lambda_2)
  double azimuth_deg = 0.0;   ///< major axis, clockwise from north (toward east), in [0, 180)
  double probability = 0.0;   ///< content for a 2-D normal: 1 - exp(-k^2/2)
};

struct PointDispersion {
  std::size_t n = 0;
  NorthEast mean;
  Covariance2 covariance;             ///< sample covariance, divisor n - 1
  std::array<Ellipse, 3> ellipses{};  ///< k = 1, 2, 3
  double cep_empirical_m = 0.0;       ///< median distance from the mean point (type 7 median)
  double cep_normal_m = 0.0;          ///< CepFromCovariance(covariance)
};

/// Probability content of the k-sigma ellipse of a 2-D normal: d^2 is chi-square with 2
/// degrees of freedom, so P(d <= k) = 1 - exp(-k^2 / 2): 39.35 % (k = 1), 86.47 % (2),
/// 98.89 % (3).
double EllipseProbability(double k);

/// The k-sigma ellipse of C = [[nn, ne], [ne, ee]]: eigenvalues
/// lambda_1,2 = (nn + ee)/2 +/- hypot((nn - ee)/2, ne), axes k sqrt(lambda), and the major
/// axis azimuth theta = atan2(2 ne, nn - ee) / 2 (angle from the north axis toward east,
/// mapped to [0, 180)). A circular covariance (no preferred axis) gives azimuth 0. C must
/// be positive semi-definite; a slightly negative lambda_2 (rounding) is taken as 0.
Ellipse EllipseFromCovariance(const Covariance2& cov, double k);

/// P(|X - mean| <= r) for X ~ N(mean, C): with independent components along the principal
/// axes, sigma_1 >= sigma_2 > 0, and x = r sin(phi) along the major axis,
///   P(r) = 2 int_0^{pi/2} (r cos(phi) / sigma_1) phi_N(r sin(phi) / sigma_1)
///                          erf(r cos(phi) / (sigma_2 sqrt 2)) dphi,
/// by adaptive Simpson quadrature (absolute error < 1e-14); sigma_2 = 0 gives the 1-D
/// result erf(r / (sigma_1 sqrt 2)). (This is the x-integral of the density over the
/// disk, int phi_1(x) [2 Phi(sqrt(r^2 - x^2) / sigma_2) - 1] dx, which stays smooth as
/// sigma_2 -> 0, unlike the polar form (1 / (2 pi sigma_1 sigma_2)) int (1 - exp(-r^2 w/2))
/// / w dtheta, w = cos^2/lambda_1 + sin^2/lambda_2.)
double CircleProbability(const Covariance2& cov, double r);

/// CEP of a 2-D normal: the radius r about the mean with CircleProbability(cov, r) = 0.5,
/// by the Illinois method (regula falsi) bracketed by [0, 1.2 sigma_1], to ~1e-15
/// relative. Limits: a circular sigma gives sigma sqrt(2 ln 2) = 1.177410 sigma;
/// sigma_2 = 0 gives Phi^-1(0.75) sigma_1 = 0.674490 sigma_1. Zero covariance gives 0.
double CepFromCovariance(const Covariance2& cov);

/// Mean point, sample covariance (divisor n - 1), the 1/2/3-sigma ellipses and both CEPs
/// of the points (north[i], east[i]), which must be finite. The sizes must agree; otherwise,
/// and for n = 0, everything but n is NaN. For n = 1 the covariance, ellipses and normal
/// CEP are NaN and the empirical CEP 0.
PointDispersion Disperse2D(std::span<const double> north, std::span<const double> east);

/// The outline of an ellipse about center for plots: points >= 2 points at equal steps of
/// the parametric angle t = 2 pi i / (points - 1), i = 0 .. points - 1,
///   p(t) = center + a cos(t) u + b sin(t) v,
/// u = (cos az, sin az) the major axis and v = (-sin az, cos az) the minor one in
/// (north, east); the last point equals the first (a closed polyline). Fewer than 2 points
/// gives an empty outline.
std::vector<NorthEast> EllipseOutline(const NorthEast& center, const Ellipse& e,
                                      std::size_t points = 73);

}  // namespace sixdof
