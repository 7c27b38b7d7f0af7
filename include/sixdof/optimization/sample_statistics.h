#pragma once
// Statistics of a metric over a fixed set of N dispersion samples m_1..m_N (the robust design's
// sample-average approximation), each smooth in the m_i, with its weights w_i = d stat / d m_i so
// that the gradient of the statistic in the design is sum_i w_i grad m_i (the samples' AD
// gradients, summed in sample order).
//
// Smoothing (width eps > 0, in the metric's units): the logistic kernel
// sigma(z) = 1 / (1 + exp(-z)) replaces the step of the empirical distribution function,
//   F_eps(t) = (1/N) sum_i sigma((t - m_i) / eps),
// and the softplus eps log(1 + exp(z / eps)) replaces max(0, z) in Rockafellar & Uryasev's
// (2000) CVaR formula
//   CVaR_alpha = min_t  t + 1 / ((1 - alpha) N) sum_i max(0, m_i - t).
// The smooth quantile q_eps solves F_eps(q) = alpha; it is also the minimizing t of the smooth
// CVaR (the stationarity condition of the softplus form is F_eps(t) = alpha), so
//   CVaR_eps = q_eps + eps / ((1 - alpha) N) sum_i log(1 + exp((m_i - q_eps) / eps)).
// As eps -> 0 q_eps tends to the order statistic m_(ceil(alpha N)) (alpha N not an integer) and
// CVaR_eps decreases to the empirical CVaR with 0 <= CVaR_eps - CVaR <= eps log 2 / (1 - alpha)
// (softplus exceeds max(0, z) by at most eps log 2). CVaR_eps is an upper bound of CVaR_alpha,
// itself an upper bound of the alpha-quantile: CVaR_eps(1 - p) <= L implies that at most a
// fraction p of the samples exceed L (the chance constraint's conservative approximation,
// Nemirovski & Shapiro 2006).

#include <span>
#include <vector>

namespace sixdof {

/// A statistic's value and its weights d value / d m_i.
struct SampleStatistic {
  double value = 0.0;
  std::vector<double> weights;
};

/// (1/N) sum m_i (compensated sum); weights 1/N.
SampleStatistic SampleMean(std::span<const double> m);

/// mean + k s, s the sample standard deviation (divisor N - 1, N >= 2); weights
/// 1/N + k (m_i - mean) / ((N - 1) s) (1/N where s = 0, a subgradient).
SampleStatistic SampleMeanPlusStd(std::span<const double> m, double k);

/// The smooth alpha-quantile q_eps (F_eps(q) = alpha, alpha in (0, 1), eps > 0): Newton on the
/// monotone F_eps within a bisection bracket; weights w_i = sigma'_i / sum_j sigma'_j with
/// sigma'_i = sigma'((q - m_i) / eps) (implicit differentiation), formed relative to the largest
/// so that they do not underflow.
SampleStatistic SmoothQuantile(std::span<const double> m, double alpha, double eps);

/// The smooth CVaR_eps at level alpha (the mean of the worst 1 - alpha, smoothed); weights
/// sigma((m_i - q_eps) / eps) / ((1 - alpha) N) (they sum to 1).
SampleStatistic SmoothCvar(std::span<const double> m, double alpha, double eps);

/// The empirical forms the smooth ones converge to: the order statistic m_(ceil(alpha N)) and
/// the Rockafellar-Uryasev CVaR at t = that order statistic.
double EmpiricalQuantile(std::span<const double> m, double alpha);
double EmpiricalCvar(std::span<const double> m, double alpha);

}  // namespace sixdof
