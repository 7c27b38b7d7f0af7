#include "sixdof/montecarlo/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sixdof/montecarlo/normal.h"
#include "sixdof/montecarlo/special_functions.h"

namespace sixdof {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool ValidConfidence(double c) { return c > 0.0 && c < 1.0; }

/// Neumaier's compensated sum.
double CompensatedSum(std::span<const double> x) {
  double sum = 0.0;
  double comp = 0.0;
  for (double v : x) {
    const double t = sum + v;
    comp += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
    sum = t;
  }
  return sum + comp;
}

/// Largest k in [0, n-1] with BinomialCdf(k) <= half, or -1.
long LowerRankIndex(long n, double p, double half) {
  if (BinomialCdf(0, n, p) > half) return -1;
  long lo = 0;  // F(lo) <= half
  long hi = n;  // F(n) = 1 > half
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    (BinomialCdf(mid, n, p) <= half ? lo : hi) = mid;
  }
  return lo;
}

/// Smallest u in [1, n] with BinomialUpperTail(u) <= half, or n + 1.
long UpperRank(long n, double p, double half) {
  if (BinomialUpperTail(n, n, p) > half) return n + 1;
  long lo = 0;  // P(B >= 0) = 1 > half
  long hi = n;  // tail(hi) <= half
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    (BinomialUpperTail(mid, n, p) <= half ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

double Percentile(std::span<const double> sorted, double p) {
  const std::size_t n = sorted.size();
  if (n == 0 || std::isnan(p)) return kNaN;
  const double h = static_cast<double>(n - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t j = static_cast<std::size_t>(std::floor(h));
  if (j + 1 >= n) return sorted[n - 1];
  return sorted[j] + (h - static_cast<double>(j)) * (sorted[j + 1] - sorted[j]);
}

OrderStatisticRanks PercentileRanks(std::size_t n, double p, double confidence) {
  OrderStatisticRanks r{0, 0, kNaN};
  if (n == 0 || !ValidConfidence(confidence) || !(p >= 0.0 && p <= 1.0)) return r;
  const long nn = static_cast<long>(n);
  const double half = 0.5 * (1.0 - confidence);
  const long k = LowerRankIndex(nn, p, half);  // l - 1
  const long u = UpperRank(nn, p, half);
  if (k < 0 || u > nn) return r;
  r.lower = static_cast<std::size_t>(k + 1);
  r.upper = static_cast<std::size_t>(u);
  r.coverage = 1.0 - BinomialCdf(k, nn, p) - BinomialUpperTail(u, nn, p);
  return r;
}

PercentileEstimate PercentileWithInterval(std::span<const double> sorted, double p,
                                          double confidence) {
  PercentileEstimate e{p, Percentile(sorted, p), kNaN, kNaN, kNaN};
  const OrderStatisticRanks r = PercentileRanks(sorted.size(), p, confidence);
  if (r.lower == 0) return e;
  e.lower = sorted[r.lower - 1];
  e.upper = sorted[r.upper - 1];
  e.coverage = r.coverage;
  return e;
}

SampleSummary Summarize(std::span<const double> x, double confidence) {
  SampleSummary s;
  s.n = x.size();
  s.confidence = confidence;
  const double n = static_cast<double>(s.n);
  s.mean = s.n > 0 ? CompensatedSum(x) / n : kNaN;
  s.std_dev = s.mean_lower = s.mean_upper = kNaN;
  if (s.n >= 2) {
    double sum_d = 0.0;
    double sum_d2 = 0.0;
    for (double v : x) {
      const double d = v - s.mean;
      sum_d += d;
      sum_d2 += d * d;
    }
    s.std_dev = std::sqrt(std::max(0.0, (sum_d2 - sum_d * sum_d / n) / (n - 1.0)));
    if (ValidConfidence(confidence)) {
      const double half =
          StudentTQuantile(0.5 * (1.0 + confidence), n - 1.0) * s.std_dev / std::sqrt(n);
      s.mean_lower = s.mean - half;
      s.mean_upper = s.mean + half;
    }
  }
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  s.min = s.n > 0 ? sorted.front() : kNaN;
  s.max = s.n > 0 ? sorted.back() : kNaN;
  for (std::size_t i = 0; i < kSummaryPercentiles.size(); ++i) {
    s.percentiles[i] = PercentileWithInterval(sorted, kSummaryPercentiles[i], confidence);
  }
  return s;
}

Proportion BinomialProportion(std::size_t k, std::size_t n, double confidence) {
  Proportion r;
  r.k = k;
  r.n = n;
  r.confidence = confidence;
  const double kd = static_cast<double>(k);
  const double nd = static_cast<double>(n);
  r.estimate = n > 0 ? kd / nd : kNaN;
  if (!ValidConfidence(confidence) || k > n) {
    r.lower = r.upper = r.wilson_lower = r.wilson_upper = kNaN;
    return r;
  }
  if (n == 0) {
    r.lower = r.wilson_lower = 0.0;
    r.upper = r.wilson_upper = 1.0;
    return r;
  }
  const double half = 0.5 * (1.0 - confidence);
  r.lower = k == 0 ? 0.0 : InverseRegularizedIncompleteBeta(kd, nd - kd + 1.0, half);
  // Upper bound u: I_u(k+1, n-k) = 1 - half, i.e. I_{1-u}(n-k, k+1) = half.
  r.upper = k == n ? 1.0 : 1.0 - InverseRegularizedIncompleteBeta(nd - kd, kd + 1.0, half);
  const double z = -NormalQuantile(half);
  const double z2 = z * z;
  const double center = kd + 0.5 * z2;
  const double spread = z * std::sqrt(kd * (nd - kd) / nd + 0.25 * z2);
  r.wilson_lower = std::max(0.0, (center - spread) / (nd + z2));
  r.wilson_upper = std::min(1.0, (center + spread) / (nd + z2));
  return r;
}

Proportion ExceedanceProbability(std::span<const double> x, double limit, bool above,
                                 double confidence) {
  const auto k = static_cast<std::size_t>(
      std::count_if(x.begin(), x.end(), [&](double v) { return above ? v > limit : v < limit; }));
  return BinomialProportion(k, x.size(), confidence);
}

double PearsonCorrelation(std::span<const double> x, std::span<const double> y) {
  const std::size_t n = x.size();
  if (n != y.size() || n < 2) return kNaN;
  const double mx = CompensatedSum(x) / static_cast<double>(n);
  const double my = CompensatedSum(y) / static_cast<double>(n);
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - mx;
    const double dy = y[i] - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  if (!(sxx > 0.0 && syy > 0.0)) return kNaN;
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

std::vector<double> AverageRanks(std::span<const double> x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> rank(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && x[order[j]] == x[order[i]]) ++j;
    // Ranks i+1 .. j (1-based) share their mean (i + 1 + j) / 2.
    const double r = 0.5 * static_cast<double>(i + 1 + j);
    for (std::size_t k = i; k < j; ++k) rank[order[k]] = r;
    i = j;
  }
  return rank;
}

double SpearmanCorrelation(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) return kNaN;
  const std::vector<double> rx = AverageRanks(x);
  const std::vector<double> ry = AverageRanks(y);
  return PearsonCorrelation(rx, ry);
}

KsResult KolmogorovSmirnov(std::span<const double> x, const std::function<double(double)>& cdf) {
  KsResult r{x.size(), kNaN, kNaN};
  if (x.empty()) return r;
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const double n = static_cast<double>(sorted.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double f = cdf(sorted[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  const double sn = std::sqrt(n);
  r.statistic = d;
  r.p_value = KolmogorovSurvival((sn + 0.12 + 0.11 / sn) * d);
  return r;
}

ChiSquareResult ChiSquareGoodnessOfFit(std::span<const double> observed,
                                       std::span<const double> expected, int estimated_parameters) {
  ChiSquareResult r{kNaN, kNaN, kNaN};
  if (observed.size() != expected.size() || observed.empty()) return r;
  double x2 = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (!(expected[i] > 0.0)) return r;
    const double d = observed[i] - expected[i];
    x2 += d * d / expected[i];
  }
  r.statistic = x2;
  r.dof = static_cast<double>(observed.size()) - 1.0 - estimated_parameters;
  if (r.dof > 0.0) r.p_value = ChiSquareSurvival(x2, r.dof);
  return r;
}

}  // namespace sixdof
