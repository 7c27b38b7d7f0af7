// Special functions of sixdof/montecarlo/special_functions.h. Reference values: mpmath 1.3.0
// at 40 digits (scipy is not installed here): mp.betainc(..., regularized=True),
// mp.gammainc(..., regularized=True), mp.loggamma, quantiles by bisection of those; published
// table values are quoted beside them.

#include "sixdof/montecarlo/special_functions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace sixdof {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(MonteCarloSpecialFunctions, LogGammaAndLogBeta) {
  // Stirling to x^-15 plus the shift recurrence: ~4e-15 absolute; 1e-14 leaves margin.
  EXPECT_NEAR(LogGamma(1.0), 0.0, 1e-14);
  EXPECT_NEAR(LogGamma(0.5), 0.5 * std::log(kPi), 1e-14);
  EXPECT_NEAR(LogGamma(10.0), std::log(362880.0), 1e-14);
  EXPECT_NEAR(LogGamma(0.1), 2.2527126517342059599, 1e-14);
  EXPECT_NEAR(LogGamma(100.5), 361.43554046777762156, 1e-14 * 361.4);
  EXPECT_NEAR(LogGamma(1e8), 1742068066.103834709276, 2e-16 * 1.75e9);  // 1 ulp-ish relative
  EXPECT_TRUE(std::isnan(LogGamma(0.0)));
  // ln B: Stirling branches, 1e-14 absolute on values of order 10.
  EXPECT_NEAR(LogBeta(30.0, 40.0), -48.301749095916125196, 1e-13);
  EXPECT_NEAR(LogBeta(5e5, 0.5), -5.9888164957774643103, 1e-13);
  EXPECT_NEAR(LogBeta(2.0, 3.0), std::log(1.0 / 12.0), 1e-14);  // B(2,3) = 1!2!/4! = 1/12
}

TEST(MonteCarloSpecialFunctions, RegularizedIncompleteBeta) {
  struct Case {
    double a, b, x, ref;
  } cases[] = {
      {3, 8, 0.2, 0.32220047360000003353},     {0.5, 0.5, 0.01, 0.063768560858519848583},
      {50, 2, 0.97, 0.54516343836851853543},   {1000, 3000, 0.26, 0.92702395660049473009},
      {2.5, 0.5, 0.9, 0.48958974456442755456},
  };
  // Lentz continued fraction, ~1e-15 per evaluation for moderate a, b; 1e-13 relative
  // covers the a, b ~ 1e3 case where the prefactor's logs are ~1e3.
  for (const Case& c : cases) {
    EXPECT_NEAR(RegularizedIncompleteBeta(c.a, c.b, c.x), c.ref, 1e-13 * c.ref)
        << c.a << " " << c.b;
  }
  EXPECT_EQ(RegularizedIncompleteBeta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(RegularizedIncompleteBeta(2.0, 3.0, 1.0), 1.0);
  EXPECT_TRUE(std::isnan(RegularizedIncompleteBeta(-1.0, 3.0, 0.5)));
  // I_x(1, 1) = x exactly in exact arithmetic; 1e-15 absolute for the CF's rounding.
  EXPECT_NEAR(RegularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-15);
}

TEST(MonteCarloSpecialFunctions, InverseIncompleteBetaRoundTrips) {
  const double ab[][2] = {{3, 8}, {0.5, 0.5}, {50, 2}, {1, 1e5}, {1000, 3000}, {2.5, 0.5}};
  for (const auto& q : ab) {
    for (double p : {1e-12, 1e-4, 0.025, 0.3, 0.5, 0.8, 0.975}) {
      const double x = InverseRegularizedIncompleteBeta(q[0], q[1], p);
      // Forward evaluation is good to ~1e-14 relative; the solve adds nothing beyond the
      // conditioning of p = I_x(a, b) (well-conditioned in p for these cases): 1e-12.
      EXPECT_NEAR(RegularizedIncompleteBeta(q[0], q[1], x), p, 1e-12 * p)
          << q[0] << " " << q[1] << " " << p;
    }
  }
  EXPECT_EQ(InverseRegularizedIncompleteBeta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(InverseRegularizedIncompleteBeta(2.0, 3.0, 1.0), 1.0);
  // Closed form: I_x(a, 1) = x^a, so the inverse is p^(1/a) (1e-15 relative solve accuracy).
  EXPECT_NEAR(InverseRegularizedIncompleteBeta(4.0, 1.0, 0.2), std::pow(0.2, 0.25), 1e-15);
}

TEST(MonteCarloSpecialFunctions, StudentTQuantile) {
  // Closed forms: nu = 1 (Cauchy) t = tan(pi (p - 1/2)); nu = 2: t = (2p - 1) / sqrt(2 p (1 - p)).
  for (double p : {0.6, 0.9, 0.975, 0.999}) {
    // Newton converges to ~1e-15; 1e-13 relative allows the tail's evaluation error.
    EXPECT_NEAR(StudentTQuantile(p, 1.0), std::tan(kPi * (p - 0.5)),
                1e-13 * std::tan(kPi * (p - 0.5)));
    const double t2 = (2 * p - 1) / std::sqrt(2 * p * (1 - p));
    EXPECT_NEAR(StudentTQuantile(p, 2.0), t2, 1e-13 * t2);
  }
  struct Case {
    double nu, p, ref;
  } cases[] = {
      {9, 0.975, 2.2621571627982049992},   // table: t_{0.975,9} = 2.262157
      {7, 0.975, 2.3646242515927847379},   // table: 2.364624
      {30, 0.995, 2.7499956535672249664},  // table: 2.749996
      {99, 0.975, 1.9842169515864171029}, {1000, 0.975, 1.9623390808264081039},  // table: 1.962339
      {3, 1e-10, -2225.7692846830931927}, {0.5, 0.9, 10.270324410234510724},
  };
  for (const Case& c : cases) {
    // ~1e-15 observed for nu <= 1e3; 1e-12 relative is far below the 1e-6 the CI needs.
    EXPECT_NEAR(StudentTQuantile(c.p, c.nu), c.ref, 1e-12 * std::fabs(c.ref)) << c.nu << " " << c.p;
  }
  EXPECT_EQ(StudentTQuantile(0.5, 5.0), 0.0);
  EXPECT_EQ(StudentTQuantile(1.0, 5.0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(StudentTQuantile(0.5, 0.0)));
  // Large nu tends to the normal quantile: t - z = (z^3 + z) / (4 nu) + O(nu^-2) (A&S 26.7.5).
  const double z = 1.9599639845400542;
  EXPECT_NEAR(StudentTQuantile(0.975, 1e6), z + (z * z * z + z) / 4e6, 1e-10);
}

TEST(MonteCarloSpecialFunctions, StudentTCdf) {
  // 1e-14 relative: the tail is computed directly (no 1 - x cancellation) in both halves.
  EXPECT_NEAR(StudentTCdf(2.0, 5.0), 0.94903026058507082188, 1e-14);
  EXPECT_NEAR(StudentTCdf(-3.5, 2.5), 0.026172773480160168617, 1e-14 * 0.026);
  EXPECT_NEAR(1.0 - StudentTCdf(40.0, 3.0), 0.000017190340394579264142, 1e-11 * 1.7e-5);
  EXPECT_NEAR(StudentTCdf(-40.0, 3.0), 0.000017190340394579264142, 1e-14 * 1.7e-5);
  EXPECT_NEAR(StudentTCdf(0.1, 1000.0), 0.53981781548819793664, 1e-14);
  EXPECT_EQ(StudentTCdf(0.0, 3.0), 0.5);
  for (double p : {1e-8, 0.01, 0.3, 0.7, 0.99}) {
    EXPECT_NEAR(StudentTCdf(StudentTQuantile(p, 4.0), 4.0), p, 1e-14 * std::max(p, 1e-2)) << p;
  }
}

TEST(MonteCarloSpecialFunctions, RegularizedGammaAndChiSquare) {
  struct Case {
    double a, x, p, q;
  } cases[] = {
      {0.5, 0.01, 0.11246291601828489337, 0.88753708398171510663},
      {3.7, 3, 0.41577519756924808766, 0.58422480243075191234},
      {10, 9, 0.41259175566805859376, 0.58740824433194140624},
      {50, 60, 0.91559331890630817038, 0.084406681093691829623},
      {500, 520, 0.81530885090125639576, 0.18469114909874360424},
  };
  for (const Case& c : cases) {
    // Series / Lentz CF with the Stirling-form prefactor: 1e-13 relative (observed < 1e-13
    // up to a = 5000).
    EXPECT_NEAR(RegularizedGammaP(c.a, c.x), c.p, 1e-13 * c.p) << c.a;
    EXPECT_NEAR(RegularizedGammaQ(c.a, c.x), c.q, 1e-13 * c.q) << c.a;
  }
  // Chi-square table (e.g. Abramowitz & Stegun table 26.8): chi2_{0.95}(1) = 3.841459,
  // chi2_{0.95}(10) = 18.30704; mpmath quantiles used to 20 digits; tolerance as above.
  EXPECT_NEAR(ChiSquareSurvival(3.8414588206941259584, 1.0), 0.05, 1e-13);
  EXPECT_NEAR(ChiSquareSurvival(18.307038053275146872, 10.0), 0.05, 1e-13);
  EXPECT_NEAR(ChiSquareSurvival(2.0, 2.0), std::exp(-1.0), 1e-15);  // 2 dof: exp(-x/2)
  EXPECT_EQ(ChiSquareSurvival(0.0, 3.0), 1.0);
}

TEST(MonteCarloSpecialFunctions, BinomialTailsMatchDirectSums) {
  // Independent check: sum the pmf by the recurrence pmf(k+1) = pmf(k) (n-k)/(k+1) p/(1-p).
  for (long n : {1L, 7L, 40L, 200L}) {
    for (double p : {0.01, 0.3, 0.5, 0.93}) {
      std::vector<double> pmf(static_cast<std::size_t>(n) + 1);
      pmf[0] = std::pow(1.0 - p, static_cast<double>(n));
      for (long k = 0; k < n; ++k) {
        pmf[k + 1] =
            pmf[k] * static_cast<double>(n - k) / static_cast<double>(k + 1) * p / (1.0 - p);
      }
      double cdf = 0.0;
      for (long k = 0; k <= n; ++k) {
        cdf += pmf[k];
        // The direct sum carries ~n ulps of rounding; 1e-12 absolute is ample for both.
        EXPECT_NEAR(BinomialCdf(k, n, p), cdf, 1e-12) << n << " " << p << " " << k;
        EXPECT_NEAR(BinomialUpperTail(k + 1, n, p), 1.0 - cdf, 1e-12) << n << " " << p << " " << k;
      }
    }
  }
  EXPECT_EQ(BinomialCdf(-1, 10, 0.3), 0.0);
  EXPECT_EQ(BinomialCdf(10, 10, 0.3), 1.0);
  EXPECT_EQ(BinomialUpperTail(0, 10, 0.3), 1.0);
  EXPECT_EQ(BinomialUpperTail(11, 10, 0.3), 0.0);
}

TEST(MonteCarloSpecialFunctions, KolmogorovSurvival) {
  // Critical values of the Kolmogorov distribution (Smirnov 1948 table; e.g. NR 3rd ed.
  // section 14.3.3: 1.22, 1.36, 1.63 at 10, 5, 1 %); lambdas to 20 digits from mpmath by
  // bisection on the series. Both series are truncated far below 1e-16: tolerance 1e-15.
  EXPECT_NEAR(KolmogorovSurvival(1.2238478702170823883), 0.10, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(1.3580986393225506043), 0.05, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(1.6276236115189503465), 0.01, 1e-15);
  // Either side of the switch between the two series at lambda = 1.18.
  EXPECT_NEAR(KolmogorovSurvival(0.3), 0.99999069419866543338, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(0.5), 0.96394524366487509439, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(1.0), 0.2699996716773545212, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(1.5), 0.022217962616525128721, 1e-15);
  EXPECT_NEAR(KolmogorovSurvival(2.5), 7.4533063441573416001e-6, 1e-13 * 7.45e-6);
  // At the switch itself (Q(1.18) = 0.1234538094297657, Q' = -0.58): each side within
  // 1e-15 plus |Q'| 1e-12 of the reference.
  EXPECT_NEAR(KolmogorovSurvival(1.18 - 1e-12), 0.12345380942976571391, 1e-15 + 0.6e-12);
  EXPECT_NEAR(KolmogorovSurvival(1.18 + 1e-12), 0.12345380942976571391, 1e-15 + 0.6e-12);
  EXPECT_EQ(KolmogorovSurvival(0.0), 1.0);
}

}  // namespace
}  // namespace sixdof
