// Monte Carlo statistics (sixdof/montecarlo/statistics.h). Reference values are hand
// computed, closed forms, or mpmath 1.3.0 at 40 digits (scipy is not installed here; where
// scipy would be the reference, its definition is re-implemented in exact rational Python
// arithmetic, as noted at each use).

#include "sixdof/montecarlo/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sixdof/montecarlo/special_functions.h"

namespace sixdof {
namespace {

/// Uniform (0, 1) from the (fully specified) 64-bit Mersenne twister, so results are the
/// same on every platform.
double Uniform(std::mt19937_64& gen) { return (static_cast<double>(gen() >> 11) + 0.5) * 0x1p-53; }

TEST(MonteCarloStatistics, SummarizeSmallHandComputedSet) {
  // Sorted: 2 4 4 4 5 5 7 9; mean 5, sum of squared deviations 32, s^2 = 32/7.
  const std::vector<double> x = {5, 2, 9, 4, 4, 7, 4, 5};
  const SampleSummary s = Summarize(x, 0.95);
  EXPECT_EQ(s.n, 8u);
  // Sums of small integers are exact; 1e-15 allows the sqrt and divisions.
  EXPECT_NEAR(s.mean, 5.0, 1e-15);
  EXPECT_NEAR(s.std_dev, std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
  // Half width t_{0.975,7} s / sqrt(8), t = 2.3646242515927847379 (mpmath; table 2.364624):
  // 1.7874879182362104386. The t quantile is good to ~1e-15: 1e-13.
  EXPECT_NEAR(s.mean_lower, 5.0 - 1.7874879182362104386, 1e-13);
  EXPECT_NEAR(s.mean_upper, 5.0 + 1.7874879182362104386, 1e-13);
  // Type 7: h = 7 p. p = 0.01: 2 + 0.07 * 2; 0.05: 2 + 0.35 * 2; 0.5: 4 + 0.5 * 1;
  // 0.95: 7 + 0.65 * 2; 0.99: 7 + 0.93 * 2. (1e-14: the rounding of h.)
  const double expected[] = {2.14, 2.7, 4.5, 8.3, 8.86};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(s.percentiles[i].p, kSummaryPercentiles[i]);
    EXPECT_NEAR(s.percentiles[i].value, expected[i], 1e-14) << i;
  }
  // Median interval from B ~ Bin(8, 1/2): P(B <= 0) = 1/256 <= 0.025 < P(B <= 1) = 9/256,
  // so l = 1, u = 8: [x_(1), x_(8)] = [2, 9] with coverage 1 - 2/256 (exact).
  EXPECT_EQ(s.percentiles[2].lower, 2.0);
  EXPECT_EQ(s.percentiles[2].upper, 9.0);
  EXPECT_NEAR(s.percentiles[2].coverage, 1.0 - 2.0 / 256.0, 1e-15);
  // 1 % and 99 % (and 5 %, 95 %) from 8 samples: 0.99^8 > 0.025, no interval -> NaN.
  for (int i : {0, 1, 3, 4}) {
    EXPECT_TRUE(std::isnan(s.percentiles[i].lower)) << i;
    EXPECT_TRUE(std::isnan(s.percentiles[i].upper)) << i;
  }
}

TEST(MonteCarloStatistics, SummarizeDegenerateInputs) {
  const SampleSummary empty = Summarize({}, 0.95);
  EXPECT_EQ(empty.n, 0u);
  EXPECT_TRUE(std::isnan(empty.mean) && std::isnan(empty.min) &&
              std::isnan(empty.percentiles[2].value));
  const std::vector<double> one = {3.5};
  const SampleSummary s1 = Summarize(one);
  EXPECT_EQ(s1.mean, 3.5);
  EXPECT_EQ(s1.percentiles[2].value, 3.5);
  EXPECT_TRUE(std::isnan(s1.std_dev) && std::isnan(s1.mean_lower));
  const std::vector<double> same = {2.0, 2.0, 2.0};
  const SampleSummary sc = Summarize(same);
  EXPECT_EQ(sc.std_dev, 0.0);
  EXPECT_EQ(sc.mean_lower, 2.0);
  EXPECT_EQ(sc.mean_upper, 2.0);
  EXPECT_TRUE(std::isnan(Summarize(same, 1.0).mean_lower));  // confidence must be in (0, 1)
}

TEST(MonteCarloStatistics, PercentileType7) {
  const std::vector<double> a = {1, 2, 3, 4};
  // R: quantile(1:4, c(0, .25, .5, 1)) = 1, 1.75, 2.5, 4 (type 7 is R's default).
  EXPECT_EQ(Percentile(a, 0.0), 1.0);
  EXPECT_EQ(Percentile(a, 0.25), 1.75);
  EXPECT_EQ(Percentile(a, 0.5), 2.5);
  EXPECT_EQ(Percentile(a, 1.0), 4.0);
  EXPECT_EQ(Percentile(a, 1.5), 4.0);  // clamped
  const std::vector<double> b = {1, 3, 7, 15, 31};
  EXPECT_NEAR(Percentile(b, 0.1), 1.8, 1e-15);   // h = 0.4: 1 + 0.4 * 2
  EXPECT_NEAR(Percentile(b, 0.9), 24.6, 1e-14);  // h = 3.6: 15 + 0.6 * 16
  EXPECT_TRUE(std::isnan(Percentile(std::vector<double>{}, 0.5)));
}

TEST(MonteCarloStatistics, PercentileRanksFromTheBinomial) {
  // n = 100, p = 1/2, 95 %: P(B <= 39) = 0.0176 <= 0.025 < P(B <= 40) = 0.0284, so l = 40,
  // and symmetrically u = 61; coverage sum_{k=40}^{60} C(100, k) / 2^100 = 0.96479979978229
  // (exact rational arithmetic in Python). Tolerance: the incomplete beta, 1e-13.
  const OrderStatisticRanks r = PercentileRanks(100, 0.5, 0.95);
  EXPECT_EQ(r.lower, 40u);
  EXPECT_EQ(r.upper, 61u);
  EXPECT_NEAR(r.coverage, 0.9647997997822951, 1e-13);
  // Property, for a spread of n and p: coverage >= confidence, and the ranks are the
  // tightest equal-tailed pair (one step inward breaks a tail condition).
  for (std::size_t n : {20u, 50u, 137u, 1000u, 20000u}) {
    for (double p : {0.05, 0.25, 0.5, 0.9}) {
      const OrderStatisticRanks q = PercentileRanks(n, p, 0.9);
      if (q.lower == 0) continue;
      const long nl = static_cast<long>(n);
      EXPECT_GE(q.coverage, 0.9) << n << " " << p;
      EXPECT_LE(BinomialCdf(static_cast<long>(q.lower) - 1, nl, p), 0.05);
      EXPECT_GT(BinomialCdf(static_cast<long>(q.lower), nl, p), 0.05);
      EXPECT_LE(BinomialUpperTail(static_cast<long>(q.upper), nl, p), 0.05);
      EXPECT_GT(BinomialUpperTail(static_cast<long>(q.upper) - 1, nl, p), 0.05);
    }
  }
  // The 99th percentile at 95 % needs 0.99^n <= 0.025, i.e. n >= 368.
  EXPECT_EQ(PercentileRanks(367, 0.99, 0.95).upper, 0u);
  EXPECT_TRUE(std::isnan(PercentileRanks(367, 0.99, 0.95).coverage));
  EXPECT_EQ(PercentileRanks(368, 0.99, 0.95).upper, 368u);
}

TEST(MonteCarloStatistics, PercentileIntervalCoverageBySimulation) {
  // The interval covers the true quantile (here of U(0, 1): xi_p = p) with probability
  // P(l <= B < u) whatever the law. 4000 trials of n = 50: the hit rate's standard error is
  // sqrt(c (1 - c) / 4000) <= 0.0035; 4 of them (0.014) bound it for this fixed seed.
  std::mt19937_64 gen(20240611);
  for (double p : {0.5, 0.9}) {
    const OrderStatisticRanks r = PercentileRanks(50, p, 0.95);
    ASSERT_GT(r.lower, 0u);
    int hits = 0;
    const int trials = 4000;
    for (int t = 0; t < trials; ++t) {
      std::vector<double> x(50);
      for (double& v : x) v = Uniform(gen);
      std::sort(x.begin(), x.end());
      const PercentileEstimate e = PercentileWithInterval(x, p, 0.95);
      if (e.lower <= p && p < e.upper) ++hits;
    }
    EXPECT_NEAR(static_cast<double>(hits) / trials, r.coverage, 0.014) << p;
  }
}

TEST(MonteCarloStatistics, ExceedanceClopperPearsonAndWilson) {
  const std::vector<double> x = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  const Proportion e = ExceedanceProbability(x, 0.7, true, 0.95);  // strictly above: 3
  EXPECT_EQ(e.k, 3u);
  EXPECT_EQ(e.n, 10u);
  EXPECT_EQ(e.estimate, 0.3);
  // mpmath (bisection of mp.betainc): [0.066739511177734467, 0.652452850059997295]; the
  // brief's 0.65245884 is a typo: P(B <= 3 | 10, 0.65245884) = 0.0249975, not 0.025.
  // Inverse-beta solves reach ~1e-15: 1e-12.
  EXPECT_NEAR(e.lower, 0.066739511177734467115, 1e-12);
  EXPECT_NEAR(e.upper, 0.65245285005999729504, 1e-12);
  // The defining tails, summed directly: P(B >= 3 | lower) = P(B <= 3 | upper) = 0.025.
  auto pmf_sum = [](double p, int from, int to) {
    double s = 0.0;
    for (int j = from; j <= to; ++j)
      s += std::tgamma(11.0) / (std::tgamma(j + 1.0) * std::tgamma(11.0 - j)) * std::pow(p, j) *
           std::pow(1 - p, 10 - j);
    return s;
  };
  EXPECT_NEAR(pmf_sum(e.lower, 3, 10), 0.025, 1e-13);
  EXPECT_NEAR(pmf_sum(e.upper, 0, 3), 0.025, 1e-13);
  // Wilson: (k + z^2/2 -/+ z sqrt(k(n-k)/n + z^2/4)) / (n + z^2), mpmath to 20 digits.
  EXPECT_NEAR(e.wilson_lower, 0.10779126740630102097, 1e-14);
  EXPECT_NEAR(e.wilson_upper, 0.60322185253885468012, 1e-14);
  EXPECT_EQ(ExceedanceProbability(x, 0.25, false).k, 2u);  // strictly below: 0.1, 0.2
  EXPECT_EQ(ExceedanceProbability(x, 0.2, false).k, 1u);   // 0.2 itself is not below
  // k = 0 and k = n: closed forms 1 - (alpha/2)^(1/n) and (alpha/2)^(1/n).
  const Proportion none = ExceedanceProbability(x, 5.0);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, 1.0 - std::pow(0.025, 0.1), 1e-14);
  const Proportion all = ExceedanceProbability(x, -5.0);
  EXPECT_NEAR(all.lower, std::pow(0.025, 0.1), 1e-14);
  EXPECT_EQ(all.upper, 1.0);
  const Proportion zero = BinomialProportion(0, 0);
  EXPECT_TRUE(std::isnan(zero.estimate));
  EXPECT_EQ(zero.lower, 0.0);
  EXPECT_EQ(zero.upper, 1.0);
  EXPECT_TRUE(std::isnan(BinomialProportion(3, 10, 0.0).lower));
}

TEST(MonteCarloStatistics, PearsonAndSpearman) {
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const std::vector<double> y = {2, 4, 5, 4, 5};
  // sum dx dy = 6, sum dx^2 = 10, sum dy^2 = 6: r = 6 / sqrt(60) = sqrt(0.6); 1e-15.
  EXPECT_NEAR(PearsonCorrelation(x, y), std::sqrt(0.6), 1e-15);
  const std::vector<double> lin = {4, 7, 10, 13, 16};
  EXPECT_NEAR(PearsonCorrelation(x, lin), 1.0, 1e-15);
  const std::vector<double> neg = {5, 3, 1, -1, -3};
  EXPECT_NEAR(PearsonCorrelation(x, neg), -1.0, 1e-15);
  const std::vector<double> flat = {1, 1, 1, 1, 1};
  EXPECT_TRUE(std::isnan(PearsonCorrelation(x, flat)));
  EXPECT_TRUE(std::isnan(PearsonCorrelation(x, std::vector<double>{1, 2})));
  // Ties: average ranks (scipy.stats.rankdata 'average': #less + (#equal + 1)/2) and their
  // Pearson correlation, as scipy.stats.spearmanr defines it. scipy is not installed, so the
  // value was computed in exact rational Python from that definition: sum = 297/4, 80, 81,
  // rho = 297 / (144 sqrt 5) = 0.9223780407186633. Tolerance 1e-15 (rank arithmetic exact).
  const std::vector<double> tx = {1, 2, 2, 3, 4, 4, 4, 5, 6, 7};
  const std::vector<double> ty = {2, 1, 3, 3, 6, 5, 5, 8, 7, 7};
  const std::vector<double> rank = AverageRanks(tx);
  const std::vector<double> expected_rank = {1, 2.5, 2.5, 4, 6, 6, 6, 8, 9, 10};
  EXPECT_EQ(rank, expected_rank);
  EXPECT_NEAR(SpearmanCorrelation(tx, ty), 297.0 / (144.0 * std::sqrt(5.0)), 1e-15);
  EXPECT_NEAR(SpearmanCorrelation(ty, tx), 297.0 / (144.0 * std::sqrt(5.0)), 1e-15);
  // No ties: the classic 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 6 * 28 / 210 = 0.2.
  const std::vector<double> ax = {10, 20, 30, 40, 50, 60};
  const std::vector<double> ay = {3, 1, 4, 1.5, 9, 2.6};
  EXPECT_NEAR(SpearmanCorrelation(ax, ay), 0.2, 1e-15);
  // Monotone but nonlinear: rho = 1 while Pearson is below 1.
  const std::vector<double> cube = {1, 8, 27, 64, 125};
  EXPECT_NEAR(SpearmanCorrelation(x, cube), 1.0, 1e-15);
  EXPECT_LT(PearsonCorrelation(x, cube), 0.99);
}

TEST(MonteCarloStatistics, KolmogorovSmirnovTest) {
  const auto uniform = [](double v) { return std::clamp(v, 0.0, 1.0); };
  // D by hand: max(1/3 - 0.1, 2/3 - 0.4, 1 - 0.7) = 0.3; p = Q_KS((sqrt 3 + 0.12 +
  // 0.11/sqrt 3) 0.3) = Q_KS(0.5746678011539208) = 0.89594472765883001222 (mpmath series).
  const std::vector<double> x = {0.7, 0.1, 0.4};
  const KsResult r = KolmogorovSmirnov(x, uniform);
  EXPECT_EQ(r.n, 3u);
  EXPECT_NEAR(r.statistic, 0.3, 1e-15);
  EXPECT_NEAR(r.p_value, 0.89594472765883001222, 1e-14);  // series truncation < 1e-16
  // 2000 uniforms: against the right law D stays below the 1 % critical value 1.63/sqrt(n)
  // for this fixed seed; against F(x) = x^2 (D ~ max(x - x^2) = 1/4) p collapses.
  std::mt19937_64 gen(7);
  std::vector<double> u(2000);
  for (double& v : u) v = Uniform(gen);
  const KsResult good = KolmogorovSmirnov(u, uniform);
  EXPECT_GT(good.p_value, 0.01);
  EXPECT_LT(good.statistic, 1.63 / std::sqrt(2000.0));
  const KsResult bad = KolmogorovSmirnov(u, [](double v) { return v * v; });
  EXPECT_NEAR(bad.statistic, 0.25, 0.03);
  EXPECT_LT(bad.p_value, 1e-10);
  EXPECT_TRUE(std::isnan(KolmogorovSmirnov({}, uniform).p_value));
}

TEST(MonteCarloStatistics, ChiSquareGoodnessOfFit) {
  // 88 rolls of a die: X^2 = sum (O - 88/6)^2 / (88/6) = 29.333 / 14.667 = 2 exactly;
  // dof 5, p = Q(2.5, 1) = 0.84914503608460963623 (mpmath gammainc). 1e-14 relative.
  const std::vector<double> observed = {16, 18, 16, 14, 12, 12};
  const std::vector<double> expected(6, 88.0 / 6.0);
  const ChiSquareResult r = ChiSquareGoodnessOfFit(observed, expected);
  EXPECT_NEAR(r.statistic, 2.0, 1e-14);
  EXPECT_EQ(r.dof, 5.0);
  EXPECT_NEAR(r.p_value, 0.84914503608460963623, 1e-14);
  const ChiSquareResult fitted = ChiSquareGoodnessOfFit(observed, expected, 2);
  EXPECT_EQ(fitted.dof, 3.0);
  EXPECT_NEAR(fitted.p_value, ChiSquareSurvival(2.0, 3.0), 1e-16);
  EXPECT_TRUE(std::isnan(ChiSquareGoodnessOfFit(observed, std::vector<double>(5, 1.0)).statistic));
  const std::vector<double> with_zero = {1, 0, 1, 1, 1, 1};
  EXPECT_TRUE(std::isnan(ChiSquareGoodnessOfFit(observed, with_zero).statistic));
}

}  // namespace
}  // namespace sixdof
