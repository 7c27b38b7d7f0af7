#pragma once
// Statistics of a Monte Carlo dispersion analysis: sample summary with confidence intervals,
// percentiles with distribution-free intervals, exceedance probabilities, correlations and
// goodness-of-fit tests. Plain double code. Every input sample must be finite: the caller
// removes failed runs (NaN results) beforehand and reports how many there were. A confidence
// level must lie in (0, 1); any other value gives NaN intervals.

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace sixdof {

/// The percentiles reported by Summarize, as probabilities.
inline constexpr std::array<double, 5> kSummaryPercentiles = {0.01, 0.05, 0.50, 0.95, 0.99};

/// A percentile with its distribution-free confidence interval [x_(l), x_(u)].
struct PercentileEstimate {
  double p = 0.0;         ///< probability in [0, 1]
  double value = 0.0;     ///< Hyndman-Fan type 7 estimate (see Percentile)
  double lower = 0.0;     ///< order statistic x_(l); NaN when n is too small (see PercentileRanks)
  double upper = 0.0;     ///< order statistic x_(u); NaN likewise
  double coverage = 0.0;  ///< exact coverage P(l <= B < u) >= confidence; NaN likewise
};

struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double std_dev = 0.0;  ///< sample standard deviation (divisor n - 1); NaN for n < 2
  double min = 0.0;
  double max = 0.0;
  double confidence = 0.0;
  double mean_lower = 0.0;  ///< Student t interval of the mean; NaN for n < 2
  double mean_upper = 0.0;
  std::array<PercentileEstimate, 5> percentiles{};  ///< at kSummaryPercentiles
};

/// n, mean, standard deviation, extremes, the mean's interval
/// mean -/+ t_{(1+c)/2, n-1} s / sqrt(n) (Student t quantile from StudentTQuantile), and the
/// percentiles 1, 5, 50, 95, 99 % with their order-statistic intervals (PercentileRanks).
/// The mean is a compensated (Neumaier) sum, the variance the corrected two-pass formula
/// (sum d^2 - (sum d)^2 / n) / (n - 1), d = x - mean (Chan, Golub & LeVeque 1983).
/// n = 0 gives NaN everywhere but n; n = 1 gives NaN std_dev and intervals.
SampleSummary Summarize(std::span<const double> x, double confidence = 0.95);

/// Percentile of ascending-sorted data, Hyndman & Fan (1996) type 7 (R's default, NumPy's
/// "linear"): h = (n - 1) p, j = floor(h), Q = x_[j] + (h - j) (x_[j+1] - x_[j]) with 0-based
/// x_[.]; p is clamped to [0, 1]. Empty data gives NaN.
double Percentile(std::span<const double> sorted, double p);

/// 1-based ranks l < u of the order statistics bounding the p-quantile, and their coverage.
struct OrderStatisticRanks {
  std::size_t lower = 0;  ///< 0 when no two-sided interval exists
  std::size_t upper = 0;  ///< 0 likewise
  double coverage = 0.0;  ///< P(l <= B < u); NaN when no interval exists
};

/// Distribution-free (binomial) interval of the p-quantile from n samples: with
/// B ~ Binomial(n, p), P(x_(l) <= xi_p < x_(u)) = P(l <= B < u) for any continuous law.
/// Equal tails: l is the largest rank with P(B <= l - 1) <= alpha/2 and u the smallest with
/// P(B >= u) <= alpha/2, alpha = 1 - confidence, so the coverage is >= confidence (Conover,
/// Practical Nonparametric Statistics, 3rd ed., section 3.2; Hahn & Meeker, Statistical
/// Intervals, section 5.2). When no l >= 1 or no u <= n qualifies (n too small for this p
/// and confidence, e.g. n < 368 for p = 0.01 or 0.99 at 95 %), ranks are 0, coverage NaN.
/// Example: n = 100, p = 0.5, 95 % gives l = 40, u = 61, coverage 0.9648.
OrderStatisticRanks PercentileRanks(std::size_t n, double p, double confidence = 0.95);

/// Type 7 percentile of ascending-sorted data with the interval of PercentileRanks
/// (lower = sorted[l - 1], upper = sorted[u - 1]; NaN bounds when no interval exists).
PercentileEstimate PercentileWithInterval(std::span<const double> sorted, double p,
                                          double confidence = 0.95);

/// A binomial proportion k / n with its confidence intervals.
struct Proportion {
  std::size_t k = 0;
  std::size_t n = 0;
  double estimate = 0.0;  ///< k / n; NaN for n = 0
  double confidence = 0.0;
  double lower = 0.0;  ///< Clopper-Pearson exact interval
  double upper = 0.0;
  double wilson_lower = 0.0;  ///< Wilson score interval
  double wilson_upper = 0.0;
};

/// k / n with the Clopper-Pearson (1934) exact interval
/// [B^-1(alpha/2; k, n-k+1), B^-1(1-alpha/2; k+1, n-k)], B^-1 the inverse regularized
/// incomplete beta (InverseRegularizedIncompleteBeta), lower 0 for k = 0 and upper 1 for
/// k = n, and the Wilson (1927) score interval
/// (k + z^2/2 -/+ z sqrt(k (n-k) / n + z^2/4)) / (n + z^2), z = Phi^-1(1 - alpha/2).
/// n = 0 gives [0, 1] for both. E.g. k = 3, n = 10, 95 %: [0.06673951, 0.65245884].
Proportion BinomialProportion(std::size_t k, std::size_t n, double confidence = 0.95);

/// Probability that a sample exceeds limit: k counts x > limit (above) or x < limit (not
/// above), strictly; then BinomialProportion(k, x.size(), confidence).
Proportion ExceedanceProbability(std::span<const double> x, double limit, bool above = true,
                                 double confidence = 0.95);

/// Pearson correlation r = sum dx dy / sqrt(sum dx^2 sum dy^2) (two-pass, clamped to [-1, 1]).
/// NaN when the sizes differ, n < 2, or either sample is constant.
double PearsonCorrelation(std::span<const double> x, std::span<const double> y);

/// 1-based ranks, ties given the average of the ranks they span (the "fractional" ranking).
std::vector<double> AverageRanks(std::span<const double> x);

/// Spearman rank correlation: PearsonCorrelation of the AverageRanks of x and y (so ties are
/// handled as in scipy.stats.spearmanr). NaN as for PearsonCorrelation.
double SpearmanCorrelation(std::span<const double> x, std::span<const double> y);

struct KsResult {
  std::size_t n = 0;
  double statistic = 0.0;  ///< D = sup |F_n(x) - F(x)|
  double p_value = 0.0;    ///< asymptotic, with Stephens' correction
};

/// One-sample Kolmogorov-Smirnov test against a continuous distribution function cdf:
/// D = max_i max(i/n - F(x_(i)), F(x_(i)) - (i-1)/n) and p = Q_KS((sqrt(n) + 0.12 +
/// 0.11/sqrt(n)) D) (Stephens 1970; Numerical Recipes 3rd ed. eq. 14.3.18), Q_KS from
/// KolmogorovSurvival; the approximation is good already for n >= 4 or so (NR). n = 0: NaN.
KsResult KolmogorovSmirnov(std::span<const double> x, const std::function<double(double)>& cdf);

struct ChiSquareResult {
  double statistic = 0.0;  ///< X^2 = sum (O_i - E_i)^2 / E_i
  double dof = 0.0;        ///< bins - 1 - estimated_parameters
  double p_value = 0.0;    ///< Q(dof/2, X^2/2) (ChiSquareSurvival)
};

/// Pearson chi-square goodness of fit of observed counts to expected counts (same sum
/// assumed; the usual validity rule is every E_i >= 5). NaN when the sizes differ, a bin
/// has E_i <= 0, or dof <= 0.
ChiSquareResult ChiSquareGoodnessOfFit(std::span<const double> observed,
                                       std::span<const double> expected,
                                       int estimated_parameters = 0);

}  // namespace sixdof
