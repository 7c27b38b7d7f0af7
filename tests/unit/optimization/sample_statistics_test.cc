// The robust design's statistics (optimization/sample_statistics.h) against their closed forms
// and empirical limits, and their weights against central differences.

#include "sixdof/optimization/sample_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace sixdof {
namespace {

std::vector<double> Samples(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> d(0.0, 0.5);  // skewed, like a peak angle of attack
  std::vector<double> m(n);
  for (double& v : m) v = d(rng);
  return m;
}

/// Central differences of `f` in each m_i against the statistic's weights. Step 1e-6 of the
/// spread: truncation O(h^2 f''') and round-off 1e-16 / 1e-6 are both below 1e-8 relative.
void ExpectWeightsMatchDifferences(const std::function<SampleStatistic(std::span<const double>)>& f,
                                   std::vector<double> m) {
  const SampleStatistic s = f(m);
  const double h = 1e-6;
  double largest = 0.0;
  for (double w : s.weights) largest = std::max(largest, std::abs(w));
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double mi = m[i];
    m[i] = mi + h;
    const double up = f(m).value;
    m[i] = mi - h;
    const double down = f(m).value;
    m[i] = mi;
    EXPECT_NEAR(s.weights[i], (up - down) / (2.0 * h), 1e-6 * largest) << "sample " << i;
  }
}

TEST(SampleStatistics, MeanAndStandardDeviationMatchTheirFormulas) {
  const std::vector<double> m = {1.0, 2.0, 4.0, 7.0};
  EXPECT_DOUBLE_EQ(SampleMean(m).value, 3.5);
  // s^2 = (6.25 + 2.25 + 0.25 + 12.25) / 3 = 7.
  EXPECT_NEAR(SampleMeanPlusStd(m, 2.0).value, 3.5 + 2.0 * std::sqrt(7.0), 1e-14);
  ExpectWeightsMatchDifferences([](std::span<const double> x) { return SampleMeanPlusStd(x, 1.645); },
                                Samples(40, 1));
}

TEST(SampleStatistics, SmoothQuantileConvergesToTheOrderStatistic) {
  const std::vector<double> m = Samples(64, 2);
  const double alpha = 0.95;  // alpha N = 60.8: the 61st order statistic
  const double target = EmpiricalQuantile(m, alpha);
  double previous = HUGE_VAL;
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const double error = std::abs(SmoothQuantile(m, alpha, eps).value - target);
    EXPECT_LT(error, previous * 1.0001) << "eps " << eps;  // no worse as eps shrinks
    previous = error;
  }
  // At eps = 1e-5 (the gaps between order statistics here are ~1e-2) the sigmoid terms of the
  // other samples are exp(-1000) from their limits: q sits on the order statistic within ~eps.
  EXPECT_LT(previous, 1e-4);
  const SampleStatistic q = SmoothQuantile(m, alpha, 1e-3);
  double sum = 0.0;
  for (double w : q.weights) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-14);
}

TEST(SampleStatistics, SmoothCvarExceedsTheEmpiricalOneByAtMostEpsLog2) {
  const std::vector<double> m = Samples(64, 3);
  const double alpha = 0.9;
  const double exact = EmpiricalCvar(m, alpha);
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const double smooth = SmoothCvar(m, alpha, eps).value;
    EXPECT_GE(smooth, exact - 1e-13) << "eps " << eps;
    EXPECT_LE(smooth - exact, eps * std::log(2.0) / (1.0 - alpha) + 1e-13) << "eps " << eps;
  }
  // The empirical form is the Rockafellar-Uryasev function at its minimizer: checked against
  // its minimum over t at every sample (the function is piecewise linear with kinks there).
  double best = HUGE_VAL;
  for (double t : m) {
    double excess = 0.0;
    for (double v : m) excess += std::max(0.0, v - t);
    best = std::min(best, t + excess / ((1.0 - alpha) * 64.0));
  }
  EXPECT_NEAR(exact, best, 1e-12);
}

TEST(SampleStatistics, WeightsAreTheDerivatives) {
  ExpectWeightsMatchDifferences([](std::span<const double> x) { return SmoothQuantile(x, 0.95, 0.05); },
                                Samples(32, 4));
  ExpectWeightsMatchDifferences([](std::span<const double> x) { return SmoothCvar(x, 0.95, 0.05); },
                                Samples(32, 5));
}

TEST(SampleStatistics, ACvarBelowTheLimitBoundsTheExceedanceFraction) {
  // The chance constraint's approximation: CVaR_eps at 1 - p <= L => at most p N samples > L.
  for (unsigned seed = 10; seed < 30; ++seed) {
    const std::vector<double> m = Samples(100, seed);
    const double p = 0.05;
    const double limit = SmoothCvar(m, 1.0 - p, 0.01).value;
    int above = 0;
    for (double v : m) above += v > limit ? 1 : 0;
    EXPECT_LE(above, 5) << "seed " << seed;
  }
}

}  // namespace
}  // namespace sixdof
