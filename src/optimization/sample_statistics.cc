#include "sixdof/optimization/sample_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sixdof {
namespace {

double Logistic(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

/// log sigma'(z) = log(sigma(z) sigma(-z)) = -|z| - 2 log(1 + exp(-|z|)).
double LogLogisticSlope(double z) { return -std::abs(z) - 2.0 * std::log1p(std::exp(-std::abs(z))); }

/// log(1 + exp(z)) without overflow.
double Softplus(double z) { return std::max(z, 0.0) + std::log1p(std::exp(-std::abs(z))); }

/// Neumaier's compensated sum.
double Sum(std::span<const double> x) {
  double s = 0.0, c = 0.0;
  for (double v : x) {
    const double t = s + v;
    c += std::abs(s) >= std::abs(v) ? (s - t) + v : (v - t) + s;
    s = t;
  }
  return s + c;
}

/// F_eps(t) - alpha and its derivative.
void Residual(std::span<const double> m, double alpha, double eps, double t, double* g, double* dg) {
  double f = 0.0, df = 0.0;
  for (double mi : m) {
    const double z = (t - mi) / eps;
    f += Logistic(z);
    df += std::exp(LogLogisticSlope(z));
  }
  const double n = static_cast<double>(m.size());
  *g = f / n - alpha;
  *dg = df / (n * eps);
}

/// q with F_eps(q) = alpha.
double SolveQuantile(std::span<const double> m, double alpha, double eps) {
  const auto [lo_it, hi_it] = std::minmax_element(m.begin(), m.end());
  // F_eps(min - 40 eps) < exp(-40) and F_eps(max + 40 eps) > 1 - exp(-40): a bracket for
  // alpha in [1e-17, 1 - 1e-17].
  double lo = *lo_it - 40.0 * eps, hi = *hi_it + 40.0 * eps;
  double q = std::clamp(EmpiricalQuantile(m, alpha), lo, hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    double g = 0.0, dg = 0.0;
    Residual(m, alpha, eps, q, &g, &dg);
    if (g == 0.0) return q;
    (g > 0.0 ? hi : lo) = q;
    double next = dg > 0.0 ? q - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const double change = std::abs(next - q);
    q = next;
    if (change <= 1e-15 * (std::abs(q) + eps) || hi - lo <= 1e-15 * (std::abs(q) + eps)) break;
  }
  return q;
}

}  // namespace

SampleStatistic SampleMean(std::span<const double> m) {
  const double n = static_cast<double>(m.size());
  return {Sum(m) / n, std::vector<double>(m.size(), 1.0 / n)};
}

SampleStatistic SampleMeanPlusStd(std::span<const double> m, double k) {
  const std::size_t n = m.size();
  const double mean = Sum(m) / static_cast<double>(n);
  std::vector<double> d2(n);
  for (std::size_t i = 0; i < n; ++i) d2[i] = (m[i] - mean) * (m[i] - mean);
  const double s = n >= 2 ? std::sqrt(Sum(d2) / static_cast<double>(n - 1)) : 0.0;
  SampleStatistic out{mean + k * s, std::vector<double>(n, 1.0 / static_cast<double>(n))};
  if (s > 0.0) {
    for (std::size_t i = 0; i < n; ++i) out.weights[i] += k * (m[i] - mean) / (static_cast<double>(n - 1) * s);
  }
  return out;
}

SampleStatistic SmoothQuantile(std::span<const double> m, double alpha, double eps) {
  const double q = SolveQuantile(m, alpha, eps);
  std::vector<double> log_slope(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) log_slope[i] = LogLogisticSlope((q - m[i]) / eps);
  const double largest = *std::max_element(log_slope.begin(), log_slope.end());
  SampleStatistic out{q, std::vector<double>(m.size())};
  for (std::size_t i = 0; i < m.size(); ++i) out.weights[i] = std::exp(log_slope[i] - largest);
  const double total = Sum(out.weights);
  for (double& w : out.weights) w /= total;
  return out;
}

SampleStatistic SmoothCvar(std::span<const double> m, double alpha, double eps) {
  const double q = SolveQuantile(m, alpha, eps);
  const double scale = 1.0 / ((1.0 - alpha) * static_cast<double>(m.size()));
  std::vector<double> tail(m.size());
  SampleStatistic out{0.0, std::vector<double>(m.size())};
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double z = (m[i] - q) / eps;
    tail[i] = eps * Softplus(z);
    out.weights[i] = scale * Logistic(z);
  }
  out.value = q + scale * Sum(tail);
  return out;
}

double EmpiricalQuantile(std::span<const double> m, double alpha) {
  std::vector<double> sorted(m.begin(), m.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  const auto rank = static_cast<std::size_t>(std::clamp(std::ceil(alpha * n), 1.0, n));
  return sorted[rank - 1];
}

double EmpiricalCvar(std::span<const double> m, double alpha) {
  const double t = EmpiricalQuantile(m, alpha);
  std::vector<double> excess(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) excess[i] = std::max(0.0, m[i] - t);
  return t + Sum(excess) / ((1.0 - alpha) * static_cast<double>(m.size()));
}

}  // namespace sixdof
