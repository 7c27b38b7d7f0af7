// Dispersion ellipses and CEP (sixdof/montecarlo/dispersion_ellipse.h). Reference values:
// closed forms, and mpmath 1.3.0 (30 digits) for the CEP of elongated normals from the
// polar form P(r) = (1 / (2 pi s1 s2)) int_0^{2 pi} (1 - exp(-r^2 w / 2)) / w dtheta,
// w = cos^2/s1^2 + sin^2/s2^2 (mp.quad, then mp.findroot) -- a different integral from the
// one the code evaluates.

#include "sixdof/montecarlo/dispersion_ellipse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sixdof/montecarlo/normal.h"

namespace sixdof {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(MonteCarloDispersion, AxisAlignedEllipse) {
  // Eigenvalues of a diagonal matrix are its entries; 1e-15 relative for the sqrt.
  const Ellipse e = EllipseFromCovariance({9.0, 0.0, 4.0}, 1.0);
  EXPECT_NEAR(e.semi_major_m, 3.0, 1e-15 * 3);
  EXPECT_NEAR(e.semi_minor_m, 2.0, 1e-15 * 2);
  EXPECT_EQ(e.azimuth_deg, 0.0);
  const Ellipse east = EllipseFromCovariance({4.0, 0.0, 9.0}, 2.0);  // major axis east
  EXPECT_NEAR(east.semi_major_m, 6.0, 1e-14);
  EXPECT_NEAR(east.semi_minor_m, 4.0, 1e-14);
  EXPECT_NEAR(east.azimuth_deg, 90.0, 1e-13);
  const Ellipse round = EllipseFromCovariance({4.0, 0.0, 4.0}, 1.0);
  EXPECT_EQ(round.azimuth_deg, 0.0);  // no preferred axis: reported 0
  EXPECT_EQ(round.semi_major_m, round.semi_minor_m);
}

TEST(MonteCarloDispersion, RotatedEllipse) {
  // C = R diag(9, 1) R^T with the major axis 30 deg east of north: nn = 9 cos^2 + sin^2 = 7,
  // ee = 9 sin^2 + cos^2 = 3, ne = 8 sin cos = 2 sqrt 3. Rounding of ne: 1e-13.
  const double ne = 2.0 * std::sqrt(3.0);
  for (double k : {1.0, 2.0, 3.0}) {
    const Ellipse e = EllipseFromCovariance({7.0, ne, 3.0}, k);
    EXPECT_NEAR(e.semi_major_m, 3.0 * k, 1e-13);
    EXPECT_NEAR(e.semi_minor_m, 1.0 * k, 1e-13);
    EXPECT_NEAR(e.azimuth_deg, 30.0, 1e-12);
    EXPECT_NEAR(e.probability, 1.0 - std::exp(-0.5 * k * k), 1e-16);
  }
  // Mirrored (negative correlation): 30 deg west of north = azimuth 150 in [0, 180).
  EXPECT_NEAR(EllipseFromCovariance({7.0, -ne, 3.0}, 1.0).azimuth_deg, 150.0, 1e-12);
  // Probability content quoted in the header: 39.35 %, 86.47 %, 98.89 %.
  EXPECT_NEAR(EllipseProbability(1.0), 0.3934693402873666, 1e-15);
  EXPECT_NEAR(EllipseProbability(2.0), 0.8646647167633873, 1e-15);
  EXPECT_NEAR(EllipseProbability(3.0), 0.9888910034617577, 1e-15);
}

TEST(MonteCarloDispersion, CepFromCovariance) {
  // Circular: P(r) = 1 - exp(-r^2 / (2 s^2)) = 1/2 at r = s sqrt(2 ln 2) = 1.177410 s.
  // Quadrature to 1e-14 in P and dP/dr ~ 0.5 / s: 1e-13 relative on r.
  const double s = 2.0;
  EXPECT_NEAR(CepFromCovariance({s * s, 0.0, s * s}), s * std::sqrt(2.0 * std::log(2.0)),
              1e-13 * s);
  // sigma_min / sigma_max = 0: the 1-D median of |x|, Phi^-1(3/4) sigma = 0.6744898 sigma.
  EXPECT_NEAR(CepFromCovariance({s * s, 0.0, 0.0}), s * NormalQuantile(0.75), 1e-13 * s);
  // Elongated, against mpmath (polar form, see top): ratio 0.5, 0.3, 0.1, 0.01 with s1 = 1.
  const double ratio[] = {0.5, 0.3, 0.1, 0.01};
  const double cep[] = {0.8704174282441622940, 0.74993512154234315338, 0.68198508827186418036,
                        0.67456388809122880586};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(CepFromCovariance({1.0, 0.0, ratio[i] * ratio[i]}), cep[i], 1e-13) << ratio[i];
  }
  // Rotation does not change the CEP: ratio 0.5 with axes at 30 deg, scaled by 3.
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  const Covariance2 rotated{9.0 * (c * c + 0.25 * sn * sn), 9.0 * (1.0 - 0.25) * sn * c,
                            9.0 * (sn * sn + 0.25 * c * c)};
  EXPECT_NEAR(CepFromCovariance(rotated), 3.0 * cep[0], 1e-12);
  // mpmath, P(1) for s1 = 1, s2 = 0.5: 0.590095329404606531670.
  EXPECT_NEAR(CircleProbability({1.0, 0.0, 0.25}, 1.0), 0.59009532940460653167, 1e-14);
  EXPECT_EQ(CepFromCovariance({0.0, 0.0, 0.0}), 0.0);
}

TEST(MonteCarloDispersion, Disperse2DHandComputed) {
  // Points (1,0), (-1,0), (0,2), (0,-2) about (10, -5): mean (10, -5), nn = 2/3, ee = 8/3,
  // ne = 0; radii 1, 1, 2, 2 -> median 1.5. Exact in binary but the divisions: 1e-15.
  const std::vector<double> north = {11, 9, 10, 10};
  const std::vector<double> east = {-5, -5, -3, -7};
  const PointDispersion d = Disperse2D(north, east);
  EXPECT_EQ(d.n, 4u);
  EXPECT_NEAR(d.mean.north_m, 10.0, 1e-15);
  EXPECT_NEAR(d.mean.east_m, -5.0, 1e-15);
  EXPECT_NEAR(d.covariance.nn, 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(d.covariance.ne, 0.0, 1e-15);
  EXPECT_NEAR(d.covariance.ee, 8.0 / 3.0, 1e-15);
  EXPECT_NEAR(d.ellipses[1].k, 2.0, 0.0);
  EXPECT_NEAR(d.ellipses[1].semi_major_m, 2.0 * std::sqrt(8.0 / 3.0), 1e-14);
  EXPECT_NEAR(d.ellipses[1].semi_minor_m, 2.0 * std::sqrt(2.0 / 3.0), 1e-14);
  EXPECT_NEAR(d.ellipses[1].azimuth_deg, 90.0, 1e-12);
  EXPECT_NEAR(d.cep_empirical_m, 1.5, 1e-15);
  EXPECT_NEAR(d.cep_normal_m, CepFromCovariance(d.covariance), 0.0);
  EXPECT_TRUE(std::isnan(Disperse2D(north, std::vector<double>{1.0}).mean.north_m));
  const PointDispersion one = Disperse2D(std::vector<double>{1.0}, std::vector<double>{2.0});
  EXPECT_EQ(one.cep_empirical_m, 0.0);
  EXPECT_TRUE(std::isnan(one.covariance.nn));
}

TEST(MonteCarloDispersion, Disperse2DSampledNormal) {
  // 20000 draws of the rotated covariance (sigma 3 and 1 at azimuth 30 deg) by
  // x = s1 z1 u + s2 z2 v. Sampling errors (fixed seed, well inside 4 standard errors):
  // variance s.e. ~ sqrt(2/n) = 1 %; the empirical CEP (a median) ~ 1 %.
  std::mt19937_64 gen(99);
  auto z = [&] { return NormalQuantile((static_cast<double>(gen() >> 11) + 0.5) * 0x1p-53); };
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  std::vector<double> north, east;
  for (int i = 0; i < 20000; ++i) {
    const double a = 3.0 * z(), b = z();
    north.push_back(100.0 + a * c - b * sn);
    east.push_back(-50.0 + a * sn + b * c);
  }
  const PointDispersion d = Disperse2D(north, east);
  EXPECT_NEAR(d.mean.north_m, 100.0, 0.1);  // s.e. 2.6 / sqrt(n) = 0.02
  EXPECT_NEAR(d.mean.east_m, -50.0, 0.1);
  EXPECT_NEAR(d.ellipses[0].semi_major_m, 3.0, 0.06);
  EXPECT_NEAR(d.ellipses[0].semi_minor_m, 1.0, 0.02);
  EXPECT_NEAR(d.ellipses[0].azimuth_deg, 30.0, 1.0);
  // CEP sampling error ~1 % each, the normal one from the covariance's ~1 % errors.
  EXPECT_NEAR(d.cep_empirical_m / d.cep_normal_m, 1.0, 0.04);
  const double exact = CepFromCovariance({7.0, 2.0 * std::sqrt(3.0), 3.0});
  EXPECT_NEAR(d.cep_normal_m / exact, 1.0, 0.03);
  EXPECT_NEAR(d.cep_empirical_m / exact, 1.0, 0.04);
}

TEST(MonteCarloDispersion, EllipseOutline) {
  const Covariance2 cov{7.0, 2.0 * std::sqrt(3.0), 3.0};
  const Ellipse e = EllipseFromCovariance(cov, 2.0);
  const NorthEast center{5.0, -2.0};
  const std::vector<NorthEast> pts = EllipseOutline(center, e, 37);
  ASSERT_EQ(pts.size(), 37u);
  EXPECT_EQ(pts.front().north_m, pts.back().north_m);
  EXPECT_EQ(pts.front().east_m, pts.back().east_m);
  // t = 0: center + a (cos 30, sin 30).
  EXPECT_NEAR(pts[0].north_m, 5.0 + 6.0 * std::cos(kPi / 6), 1e-13);
  EXPECT_NEAR(pts[0].east_m, -2.0 + 6.0 * std::sin(kPi / 6), 1e-13);
  // Every point lies on the Mahalanobis-distance-2 contour: d^2 = x^T C^-1 x = 4 (1e-12).
  const double det = cov.nn * cov.ee - cov.ne * cov.ne;
  for (const NorthEast& p : pts) {
    const double dn = p.north_m - center.north_m, de = p.east_m - center.east_m;
    const double d2 = (cov.ee * dn * dn - 2.0 * cov.ne * dn * de + cov.nn * de * de) / det;
    EXPECT_NEAR(d2, 4.0, 1e-12);
  }
  EXPECT_TRUE(EllipseOutline(center, e, 1).empty());
}

}  // namespace
}  // namespace sixdof
