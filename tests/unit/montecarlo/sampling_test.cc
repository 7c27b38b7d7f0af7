// The Monte Carlo sampling: Philox4x32-10 against Random123's known answers, the streams'
// determinism, and the distributions' draws (Kolmogorov-Smirnov and chi-square at fixed
// seeds, so each check is deterministic) and closed-form moments.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "sixdof/montecarlo/distributions.h"
#include "sixdof/montecarlo/normal.h"
#include "sixdof/montecarlo/philox.h"

namespace sixdof {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One-sample Kolmogorov-Smirnov statistic D = sup |F_n(x) - F(x)| of `x` against `cdf`.
double KolmogorovSmirnovD(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

/// The 1 % critical value of D for n draws (asymptotic, 1.628 / sqrt(n)).
double KsCritical(std::size_t n) { return 1.628 / std::sqrt(static_cast<double>(n)); }

/// n draws of `draw`, draw i from the first uniform of sample i's stream 0 (as a Monte
/// Carlo run draws them: one sample per index).
std::vector<double> DrawSamples(std::uint64_t seed, std::size_t n,
                                const std::function<double(double)>& draw) {
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(draw(SampleStream(seed, i, 0).NextUniform()));
  return x;
}

TEST(Philox, KnownAnswersOfRandom123) {
  EXPECT_EQ(Philox4x32_10({0, 0, 0, 0}, {0, 0}),
            (PhiloxCounter{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(Philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
                          {0xffffffff, 0xffffffff}),
            (PhiloxCounter{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(Philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
                          {0xa4093822, 0x299f31d0}),
            (PhiloxCounter{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(SampleStream, LayoutOfCounterAndKey) {
  // Seed 0, sample 0, stream 0, block 0 is the first known answer: words 0, 1 then 2, 3.
  const SampleStream stream(0, 0, 0);
  EXPECT_EQ(stream.BitsAt(0), 0xe169c58d6627e8d5u);
  EXPECT_EQ(stream.BitsAt(1), 0x9b00dbd8bc57ac4cu);
  // Key = seed (low, high), counter = (index low, index high, stream, block).
  const PhiloxCounter block = Philox4x32_10({0x85a308d3, 0x243f6a88, 7, 1}, {0xa4093822, 0x1});
  const SampleStream other(0x00000001a4093822u, 0x243f6a8885a308d3u, 7);
  EXPECT_EQ(other.BitsAt(2), block[0] | (std::uint64_t{block[1]} << 32));
  EXPECT_EQ(other.BitsAt(3), block[2] | (std::uint64_t{block[3]} << 32));
}

TEST(SampleStream, UniformsAreInTheOpenInterval) {
  EXPECT_EQ(UniformFromBits(0), std::ldexp(1.0, -53));
  EXPECT_EQ(UniformFromBits(~std::uint64_t{0}), 1.0 - std::ldexp(1.0, -53));
  EXPECT_LT(UniformFromBits(~std::uint64_t{0}), 1.0);
  EXPECT_EQ(UniformFromBits(std::uint64_t{1} << 63), 0.5 + std::ldexp(1.0, -53));
  // 1 - u is again a value of the grid.
  EXPECT_EQ(1.0 - UniformFromBits(0x123456789abcdef0u), UniformFromBits(~0x123456789abcdef0u));
}

TEST(SampleStream, SameInputsSameNumbersAnyOrder) {
  SampleStream a(42, 1234, 3), b(42, 1234, 3);
  std::vector<double> first;
  for (int k = 0; k < 9; ++k) first.push_back(a.NextUniform());
  for (int k = 0; k < 9; ++k) EXPECT_EQ(b.NextUniform(), first[k]);
  EXPECT_EQ(a.draws(), 9u);
  // Direct access, in reverse order, gives the same numbers as the sequence.
  const SampleStream c(42, 1234, 3);
  for (int k = 8; k >= 0; --k) EXPECT_EQ(c.UniformAt(k), first[k]);
  SampleStream d(42, 1234, 3);
  EXPECT_EQ(d.NextBits64(), c.BitsAt(0));
}

TEST(SampleStream, DifferentIndexStreamOrSeedDiffer) {
  const double base = SampleStream(42, 1234, 3).UniformAt(0);
  EXPECT_NE(SampleStream(42, 1235, 3).UniformAt(0), base);
  EXPECT_NE(SampleStream(42, 1234, 4).UniformAt(0), base);
  EXPECT_NE(SampleStream(43, 1234, 3).UniformAt(0), base);
  EXPECT_NE(SampleStream(42 + (std::uint64_t{1} << 32), 1234, 3).UniformAt(0), base);
  EXPECT_NE(SampleStream(42, 1234 + (std::uint64_t{1} << 32), 3).UniformAt(0), base);
  EXPECT_NE(SampleStream(42, 1234, 3).UniformAt(1), base);
}

TEST(Distributions, UniformPassesKolmogorovSmirnov) {
  const UniformDistribution uniform(-2.0, 3.0);
  const auto x = DrawSamples(7, 10000, [&](double u) { return uniform.Draw(u); });
  EXPECT_LT(KolmogorovSmirnovD(x, [](double v) { return (v + 2.0) / 5.0; }), KsCritical(10000));
  // Also the draws along one stream.
  SampleStream stream(7, 0, 1);
  std::vector<double> y;
  for (int k = 0; k < 10000; ++k) y.push_back(stream.NextUniform());
  EXPECT_LT(KolmogorovSmirnovD(y, [](double v) { return v; }), KsCritical(10000));
}

TEST(Distributions, NormalPassesKolmogorovSmirnov) {
  const NormalDistribution normal(3.0, 0.5);
  const auto x = DrawSamples(11, 10000, [&](double u) { return normal.Draw(u); });
  const double d = KolmogorovSmirnovD(x, [](double v) { return NormalCdf((v - 3.0) / 0.5); });
  EXPECT_LT(d, KsCritical(10000));
  EXPECT_EQ(NormalDistribution(3.0, 0.0).Draw(0.9), 3.0);
}

TEST(Distributions, TruncatedNormalPassesKolmogorovSmirnov) {
  // Standardized bounds a = -1, b = 1.5; the CDF written out here, independently of Cdf().
  const double mean = 1.0, sigma = 2.0, lower = -1.0, upper = 4.0;
  const TruncatedNormalDistribution truncated(mean, sigma, lower, upper);
  const auto x = DrawSamples(13, 10000, [&](double u) { return truncated.Draw(u); });
  const double pa = NormalCdf(-1.0), pb = NormalCdf(1.5);
  const auto cdf = [&](double v) { return (NormalCdf((v - mean) / sigma) - pa) / (pb - pa); };
  EXPECT_LT(KolmogorovSmirnovD(x, cdf), KsCritical(10000));
  for (double v : x) {
    EXPECT_GE(v, lower);
    EXPECT_LE(v, upper);
  }
  // One-sided in the upper tail (a = 2): the upper-tail form.
  const TruncatedNormalDistribution tail(0.0, 1.0, 2.0, kInf);
  const auto t = DrawSamples(17, 10000, [&](double u) { return tail.Draw(u); });
  const auto tail_cdf = [](double v) { return 1.0 - NormalCdf(-v) / NormalCdf(-2.0); };
  EXPECT_LT(KolmogorovSmirnovD(t, tail_cdf), KsCritical(10000));
}

TEST(Distributions, TruncatedNormalFarInTheTail) {
  // lower = mean + 8 sigma: Phi(8) is 1 in double, the upper-tail form keeps Q(8) = 6.2e-16.
  const double mean = 5.0, sigma = 0.25, lower = mean + 8.0 * sigma;
  const TruncatedNormalDistribution upper_tail(mean, sigma, lower, kInf);
  const TruncatedNormalDistribution lower_tail(mean, sigma, -kInf, mean - 8.0 * sigma);
  const std::vector<double> us = {UniformFromBits(0), 1e-9, 0.25, 0.5, 0.75, 1.0 - 1e-9,
                                  UniformFromBits(~std::uint64_t{0})};
  double previous = lower;
  for (double u : us) {
    const double x = upper_tail.Draw(u);
    EXPECT_TRUE(std::isfinite(x)) << u;
    EXPECT_GE(x, previous) << u;  // within bounds and monotone in u
    previous = x;
    EXPECT_NEAR(upper_tail.Cdf(x), u, 1e-12 + 1e-12 * u) << u;
    // Symmetry: the lower tail at 1 - u mirrors the upper tail at u.
    EXPECT_NEAR(lower_tail.Draw(1.0 - u) - mean, mean - x, 1e-13) << u;
  }
  // Median of the tail beyond 8: Q(x) = Q(8) / 2 at x = 8.08491100739154410 (solved with
  // 40-digit arithmetic, mpmath); 1e-12 allows the 1e-15 relative error of the probabilities
  // (about 1e-16 in x) and the rounding of (x - mean) / sigma.
  EXPECT_NEAR((upper_tail.Draw(0.5) - mean) / sigma, 8.08491100739154410, 1e-12);
  // A narrow two-sided interval there stays inside too.
  const TruncatedNormalDistribution narrow(0.0, 1.0, 8.0, 8.001);
  for (double u : us) {
    EXPECT_GE(narrow.Draw(u), 8.0);
    EXPECT_LE(narrow.Draw(u), 8.001);
  }
}

TEST(Distributions, DiscreteChoicePassesChiSquare) {
  const std::vector<double> weights = {1.0, 2.0, 3.0, 4.0};
  const DiscreteDistribution choice({10.0, 20.0, 30.0, 40.0}, weights);
  std::vector<double> counts(4, 0.0);
  for (std::uint64_t i = 0; i < 10000; ++i) {
    counts[choice.DrawIndex(SampleStream(19, i, 0).NextUniform())] += 1.0;
  }
  double chi2 = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const double expected = 10000.0 * weights[k] / 10.0;
    chi2 += (counts[k] - expected) * (counts[k] - expected) / expected;
  }
  EXPECT_LT(chi2, 16.266);  // 0.1 % critical value, 3 degrees of freedom
  // The smallest k with cumulative > u: u = 0.1 (the first boundary) is category 1.
  EXPECT_EQ(choice.DrawIndex(0.0999), 0u);
  EXPECT_EQ(choice.DrawIndex(0.1), 1u);
  EXPECT_EQ(choice.Draw(0.99), 40.0);
  // A zero weight is never chosen.
  const DiscreteDistribution gap({1.0, 2.0, 3.0}, {1.0, 0.0, 1.0});
  EXPECT_EQ(gap.DrawIndex(0.5 - 1e-16), 0u);
  EXPECT_EQ(gap.DrawIndex(0.5), 2u);
}

TEST(Distributions, CorrelatedGroupReproducesItsCovariance) {
  const std::vector<double> mean = {1.0, -2.0, 0.5}, sigma = {1.0, 2.0, 0.5};
  const std::vector<double> rho = {1.0, 0.6, -0.3, 0.6, 1.0, 0.2, -0.3, 0.2, 1.0};
  ASSERT_EQ(JointNormalGroup::CheckCorrelation(mean, sigma, rho), "");
  const auto group = JointNormalGroup::FromCorrelation(mean, sigma, rho, nullptr);
  ASSERT_TRUE(group.has_value());
  const std::vector<double>& target = group->covariance();
  const std::vector<double>& l = group->cholesky_factor();
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      double llt = 0.0;
      for (std::size_t k = 0; k < 3; ++k) llt += l[i * 3 + k] * l[j * 3 + k];
      EXPECT_NEAR(llt, sigma[i] * sigma[j] * rho[i * 3 + j], 1e-14) << i << j;
    }
  }
  const std::size_t n = 20000;
  std::vector<std::vector<double>> x;
  std::vector<double> average(3, 0.0);
  for (std::uint64_t s = 0; s < n; ++s) {
    const SampleStream stream(23, s, 5);
    x.push_back(group->Draw(std::vector<double>{stream.UniformAt(0), stream.UniformAt(1),
                                                stream.UniformAt(2)}));
    for (std::size_t i = 0; i < 3; ++i) average[i] += x.back()[i] / static_cast<double>(n);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(average[i], mean[i], 4.0 * sigma[i] / std::sqrt(double(n))) << i;
    for (std::size_t j = 0; j < 3; ++j) {
      double c = 0.0;
      for (const auto& v : x) c += (v[i] - average[i]) * (v[j] - average[j]);
      c /= static_cast<double>(n - 1);
      const double sii = target[i * 3 + i], sjj = target[j * 3 + j], sij = target[i * 3 + j];
      const double standard_error = std::sqrt((sii * sjj + sij * sij) / double(n));
      EXPECT_NEAR(c, sij, 4.0 * standard_error) << i << j;
    }
  }
  EXPECT_EQ(group->Moments(1).mean, -2.0);
  EXPECT_DOUBLE_EQ(group->Moments(1).variance, 4.0);
}

TEST(Distributions, CholeskyReportsTheFailingPivot) {
  // Positive diagonal, each pair fine, the whole not positive definite: pivot 3 fails with
  // d = 1 - 0.81 - (-0.9 - 0.81)^2 / 0.19 = -15.2.
  const std::vector<double> a = {1.0, 0.9, 0.9, 0.9, 1.0, -0.9, 0.9, -0.9, 1.0};
  std::vector<double> l;
  CholeskyFailure failure;
  EXPECT_FALSE(CholeskyFactorize(a, 3, &l, &failure));
  EXPECT_EQ(failure.pivot, 2u);
  EXPECT_NEAR(failure.value, -15.2, 1e-12);
  EXPECT_EQ(failure.Message(), "covariance not positive definite (pivot 3 = -15.2)");
  CholeskyFailure group_failure;
  EXPECT_FALSE(JointNormalGroup::FromCovariance({0.0, 0.0, 0.0}, a, &group_failure));
  EXPECT_EQ(group_failure.pivot, 2u);
  // A perfect correlation is only semi-definite: pivot 2 = 0.
  EXPECT_FALSE(JointNormalGroup::FromCorrelation({0.0, 0.0}, {1.0, 2.0},
                                                 {1.0, 1.0, 1.0, 1.0}, &failure));
  EXPECT_EQ(failure.Message("correlation"), "correlation not positive definite (pivot 2 = 0)");
}

/// Mean and variance of the normal(mean, sigma) density restricted to [lo, hi], by
/// composite Simpson with `intervals` intervals (two passes for the variance).
DistributionMoments IntegratedMoments(double mean, double sigma, double lo, double hi,
                                      int intervals) {
  const double h = (hi - lo) / intervals;
  auto simpson = [&](const std::function<double(double)>& g) {
    double sum = 0.0;
    for (int k = 0; k <= intervals; ++k) {
      const double w = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      sum += w * g(lo + k * h);
    }
    return sum * h / 3.0;
  };
  const auto pdf = [&](double x) { return NormalPdf((x - mean) / sigma) / sigma; };
  const double mass = simpson(pdf);
  const double m = simpson([&](double x) { return x * pdf(x); }) / mass;
  const double v = simpson([&](double x) { return (x - m) * (x - m) * pdf(x); }) / mass;
  return {m, v};
}

TEST(Distributions, TruncatedNormalMomentsMatchIntegration) {
  // Simpson's error is h^4 L max|f^(4)| / 180: below 1e-14 relative for these steps (h at
  // most 1.5e-4 sigma; 5e-5 sigma for the tail case, whose density decays as exp(-8 t)), and
  // the sums of 2e4..2e5 terms round to about 1e-14. The closed form is accurate to 1e-15
  // except the variance far out in a tail, a difference of terms of size a^2 (7e-13 at
  // a = 8, header). Measured differences: at most 1.4e-14, and 6.7e-13 for that variance.
  // So 1e-10 relative (1e-9 at a = 8) is met with a wide margin, while any error in the
  // formulas (a wrong sign, a missing term) shows at 1e-3 or more.
  struct Case { double mean, sigma, lower, upper, lo, hi; int intervals; double tolerance; };
  const Case cases[] = {
      {1.0, 2.0, -1.0, 4.0, -1.0, 4.0, 20000, 1e-10},           // two-sided, a = -1, b = 1.5
      {0.0, 1.0, -kInf, -3.0, -33.0, -3.0, 200000, 1e-10},      // lower tail only, b = -3
      {5.0, 0.25, 7.0, kInf, 7.0, 9.5, 200000, 1e-9},           // upper tail only, a = 8
      {0.0, 1.0, 0.5, 2.0, 0.5, 2.0, 20000, 1e-10},             // two-sided in the upper half
  };
  for (const Case& c : cases) {
    const DistributionMoments closed =
        TruncatedNormalDistribution(c.mean, c.sigma, c.lower, c.upper).Moments();
    const DistributionMoments numeric =
        IntegratedMoments(c.mean, c.sigma, c.lo, c.hi, c.intervals);
    EXPECT_NEAR(closed.mean, numeric.mean, c.tolerance * std::abs(numeric.mean)) << c.lower;
    EXPECT_NEAR(closed.variance, numeric.variance, c.tolerance * numeric.variance) << c.lower;
  }
  // Untruncated limits: the normal's own moments.
  const DistributionMoments full = TruncatedNormalDistribution(2.0, 3.0, -kInf, kInf).Moments();
  EXPECT_DOUBLE_EQ(full.mean, 2.0);
  EXPECT_DOUBLE_EQ(full.variance, 9.0);
}

TEST(Distributions, ClosedFormMomentsAndVariant) {
  const ScalarDistribution normal = NormalDistribution(1.0, 2.0);
  EXPECT_EQ(Moments(normal).mean, 1.0);
  EXPECT_EQ(Moments(normal).variance, 4.0);
  EXPECT_EQ(Draw(normal, 0.5), 1.0);
  const ScalarDistribution uniform = UniformDistribution(2.0, 8.0);
  EXPECT_EQ(Moments(uniform).mean, 5.0);
  EXPECT_EQ(Moments(uniform).variance, 3.0);
  EXPECT_EQ(Draw(uniform, 0.25), 3.5);
  const ScalarDistribution choice = DiscreteDistribution({0.0, 10.0}, {3.0, 1.0});
  EXPECT_EQ(Moments(choice).mean, 2.5);
  EXPECT_EQ(Moments(choice).variance, 18.75);
}

TEST(Distributions, ParameterChecksSayWhatIsExpected) {
  EXPECT_EQ(NormalDistribution::CheckParameters(0.0, -1.0), "a finite sigma >= 0");
  EXPECT_EQ(TruncatedNormalDistribution::CheckParameters(0.0, 1.0, 2.0, 1.0), "lower < upper");
  EXPECT_EQ(TruncatedNormalDistribution::CheckParameters(0.0, 1.0, 40.0, kInf),
            "an interval [lower, upper] within 37 sigma of the mean");
  EXPECT_EQ(TruncatedNormalDistribution::CheckParameters(0.0, 1.0, 36.0, kInf), "");
  EXPECT_EQ(UniformDistribution::CheckParameters(1.0, 0.0), "lower <= upper");
  EXPECT_EQ(DiscreteDistribution::CheckParameters({1.0, 2.0}, {0.0, 0.0}),
            "weights not all zero, finite sum");
  EXPECT_EQ(DiscreteDistribution::CheckParameters({1.0, 2.0}, {1.0, -1.0}),
            "finite weights >= 0");
  EXPECT_EQ(JointNormalGroup::CheckCorrelation({0.0, 0.0}, {1.0, 1.0}, {1.0, 0.5, 0.4, 1.0}),
            "a symmetric correlation matrix");
  EXPECT_EQ(JointNormalGroup::CheckCovariance({0.0}, {1.0, 0.0}),
            "an n x n covariance matrix, n = number of means");
}

}  // namespace
}  // namespace sixdof
