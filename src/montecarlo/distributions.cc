#include "sixdof/montecarlo/distributions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <utility>

#include "sixdof/montecarlo/normal.h"

namespace sixdof {
namespace {

/// Beyond this many sigma a one-sided interval's probability underflows (NormalCdf).
constexpr double kMaxTailSigma = 37.0;

/// A broken invariant: parameters that the validator should have refused.
void Require(const std::string& problem, const char* what) {
  if (problem.empty()) return;
  std::fprintf(stderr, "sixdof: %s: invalid parameters (expected %s)\n", what, problem.c_str());
  std::abort();
}

/// x phi(x), 0 at an infinite x (where phi is 0).
double XTimesPdf(double x) { return std::isinf(x) ? 0.0 : x * NormalPdf(x); }

}  // namespace

std::string NormalDistribution::CheckParameters(double mean, double sigma) {
  if (!std::isfinite(mean)) return "a finite mean";
  if (!std::isfinite(sigma) || sigma < 0.0) return "a finite sigma >= 0";
  return "";
}

NormalDistribution::NormalDistribution(double mean, double sigma) : mean_(mean), sigma_(sigma) {
  Require(CheckParameters(mean, sigma), "normal distribution");
}

double NormalDistribution::Draw(double u) const {
  if (sigma_ == 0.0) return mean_;
  return mean_ + sigma_ * NormalQuantile(u);
}

DistributionMoments NormalDistribution::Moments() const { return {mean_, sigma_ * sigma_}; }

std::string TruncatedNormalDistribution::CheckParameters(double mean, double sigma,
                                                         double lower, double upper) {
  if (!std::isfinite(mean)) return "a finite mean";
  if (!std::isfinite(sigma) || sigma <= 0.0) return "a finite sigma > 0";
  if (std::isnan(lower) || std::isnan(upper) || !(lower < upper)) return "lower < upper";
  if ((lower - mean) / sigma > kMaxTailSigma || (upper - mean) / sigma < -kMaxTailSigma) {
    return "an interval [lower, upper] within 37 sigma of the mean";
  }
  return "";
}

TruncatedNormalDistribution::TruncatedNormalDistribution(double mean, double sigma, double lower,
                                                         double upper)
    : mean_(mean), sigma_(sigma), lower_(lower), upper_(upper) {
  Require(CheckParameters(mean, sigma, lower, upper), "truncated normal distribution");
  a_ = (lower - mean) / sigma;
  b_ = (upper - mean) / sigma;
  upper_tail_ = a_ > 0.0;
  p_a_ = upper_tail_ ? NormalCdf(-a_) : NormalCdf(a_);
  p_b_ = upper_tail_ ? NormalCdf(-b_) : NormalCdf(b_);
}

double TruncatedNormalDistribution::Draw(double u) const {
  // Convex mix of the end probabilities: no cancellation, monotone in u.
  const double p = (1.0 - u) * p_a_ + u * p_b_;
  const double z = upper_tail_ ? -NormalQuantile(p) : NormalQuantile(p);
  return std::clamp(mean_ + sigma_ * z, lower_, upper_);
}

double TruncatedNormalDistribution::Cdf(double x) const {
  if (x <= lower_) return 0.0;
  if (x >= upper_) return 1.0;
  const double z = (x - mean_) / sigma_;
  const double f = upper_tail_ ? (p_a_ - NormalCdf(-z)) / (p_a_ - p_b_)
                               : (NormalCdf(z) - p_a_) / (p_b_ - p_a_);
  return std::clamp(f, 0.0, 1.0);
}

DistributionMoments TruncatedNormalDistribution::Moments() const {
  const double mass = upper_tail_ ? p_a_ - p_b_ : p_b_ - p_a_;
  const double lambda_a = NormalPdf(a_) / mass;
  const double lambda_b = NormalPdf(b_) / mass;
  const double shift = lambda_a - lambda_b;
  const double spread = (XTimesPdf(a_) - XTimesPdf(b_)) / mass;
  const double variance = sigma_ * sigma_ * std::max(0.0, 1.0 + spread - shift * shift);
  return {mean_ + sigma_ * shift, variance};
}

std::string UniformDistribution::CheckParameters(double lower, double upper) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return "finite lower and upper";
  if (!(lower <= upper)) return "lower <= upper";
  if (!std::isfinite(upper - lower)) return "a finite upper - lower";
  return "";
}

UniformDistribution::UniformDistribution(double lower, double upper)
    : lower_(lower), upper_(upper) {
  Require(CheckParameters(lower, upper), "uniform distribution");
}

double UniformDistribution::Draw(double u) const {
  return std::clamp(lower_ + u * (upper_ - lower_), lower_, upper_);
}

DistributionMoments UniformDistribution::Moments() const {
  const double width = upper_ - lower_;
  return {lower_ + 0.5 * width, width * width / 12.0};
}

std::string DiscreteDistribution::CheckParameters(const std::vector<double>& values,
                                                  const std::vector<double>& weights) {
  if (values.empty()) return "at least one value";
  if (weights.size() != values.size()) return "as many weights as values";
  double total = 0.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) return "finite values";
    if (!std::isfinite(weights[k]) || weights[k] < 0.0) return "finite weights >= 0";
    total += weights[k];
  }
  if (!(total > 0.0) || !std::isfinite(total)) return "weights not all zero, finite sum";
  return "";
}

DiscreteDistribution::DiscreteDistribution(std::vector<double> values,
                                           const std::vector<double>& weights)
    : values_(std::move(values)), weights_(weights) {
  Require(CheckParameters(values_, weights), "discrete distribution");
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double partial = 0.0;
  for (double w : weights) {
    partial += w;
    cumulative_.push_back(partial / total);  // the last partial sum is total: exactly 1
  }
}

std::size_t DiscreteDistribution::DrawIndex(double u) const {
  // First k with cumulative_k > u; u < 1 = cumulative_.back() always finds one.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  if (it == cumulative_.end()) return cumulative_.size() - 1;
  return static_cast<std::size_t>(it - cumulative_.begin());
}

double DiscreteDistribution::Draw(double u) const { return values_[DrawIndex(u)]; }

DistributionMoments DiscreteDistribution::Moments() const {
  const double total = std::accumulate(weights_.begin(), weights_.end(), 0.0);
  const double mean =
      std::inner_product(weights_.begin(), weights_.end(), values_.begin(), 0.0) / total;
  double variance = 0.0;  // second pass: no cancellation
  for (std::size_t k = 0; k < values_.size(); ++k) {
    variance += weights_[k] * (values_[k] - mean) * (values_[k] - mean);
  }
  return {mean, variance / total};
}

double Draw(const ScalarDistribution& distribution, double u) {
  return std::visit([u](const auto& d) { return d.Draw(u); }, distribution);
}

DistributionMoments Moments(const ScalarDistribution& distribution) {
  return std::visit([](const auto& d) { return d.Moments(); }, distribution);
}

std::string CholeskyFailure::Message(std::string_view what) const {
  char text[64];
  std::snprintf(text, sizeof text, " not positive definite (pivot %zu = %.6g)", pivot + 1, value);
  return std::string(what) + text;
}

bool CholeskyFactorize(std::span<const double> a, std::size_t n, std::vector<double>* lower,
                       CholeskyFailure* failure) {
  std::vector<double>& l = *lower;
  l.assign(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    double pivot = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) pivot -= l[j * n + k] * l[j * n + k];
    if (!(pivot > 0.0)) {  // also catches NaN
      if (failure != nullptr) *failure = {j, pivot};
      return false;
    }
    const double diagonal = std::sqrt(pivot);
    l[j * n + j] = diagonal;
    for (std::size_t i = j + 1; i < n; ++i) {
      double sum = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) sum -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = sum / diagonal;
    }
  }
  return true;
}

namespace {

/// "" when the n >= 1 means are finite and m (n x n) is finite and symmetric to `tolerance`.
std::string CheckMeanAndMatrix(const std::vector<double>& mean, const std::vector<double>& m,
                               double tolerance, const char* name) {
  const std::size_t n = mean.size();
  if (n == 0) return "at least one input in the group";
  if (!std::all_of(mean.begin(), mean.end(), [](double v) { return std::isfinite(v); })) {
    return "finite means";
  }
  if (m.size() != n * n) return "an n x n " + std::string(name) + " matrix, n = number of means";
  if (!std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); })) {
    return "a finite " + std::string(name) + " matrix";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (std::abs(m[i * n + j] - m[j * n + i]) > tolerance) {
        return "a symmetric " + std::string(name) + " matrix";
      }
    }
  }
  return "";
}

}  // namespace

std::string JointNormalGroup::CheckCorrelation(const std::vector<double>& mean,
                                               const std::vector<double>& sigma,
                                               const std::vector<double>& correlation) {
  const std::size_t n = mean.size();
  if (sigma.size() != n) return "as many sigmas as means";
  for (double s : sigma) {
    if (!std::isfinite(s) || s <= 0.0) return "finite sigmas > 0";
  }
  std::string problem = CheckMeanAndMatrix(mean, correlation, 1e-12, "correlation");
  if (!problem.empty()) return problem;
  for (std::size_t i = 0; i < n; ++i) {
    if (correlation[i * n + i] != 1.0) return "a correlation matrix with unit diagonal";
    for (std::size_t j = 0; j < n; ++j) {
      if (std::abs(correlation[i * n + j]) > 1.0) return "correlations in [-1, 1]";
    }
  }
  return "";
}

std::string JointNormalGroup::CheckCovariance(const std::vector<double>& mean,
                                              const std::vector<double>& covariance) {
  const std::size_t n = mean.size();
  double scale = 0.0;
  if (covariance.size() == n * n) {
    for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, std::abs(covariance[i * n + i]));
  }
  return CheckMeanAndMatrix(mean, covariance, 1e-12 * scale, "covariance");
}

JointNormalGroup::JointNormalGroup(std::vector<double> mean, std::vector<double> covariance,
                                   std::vector<double> lower)
    : mean_(std::move(mean)), covariance_(std::move(covariance)), lower_(std::move(lower)) {}

std::optional<JointNormalGroup> JointNormalGroup::FromCovariance(std::vector<double> mean,
                                                                 std::vector<double> covariance,
                                                                 CholeskyFailure* failure) {
  Require(CheckCovariance(mean, covariance), "jointly normal group");
  std::vector<double> lower;
  if (!CholeskyFactorize(covariance, mean.size(), &lower, failure)) return std::nullopt;
  return JointNormalGroup(std::move(mean), std::move(covariance), std::move(lower));
}

std::optional<JointNormalGroup> JointNormalGroup::FromCorrelation(
    std::vector<double> mean, const std::vector<double>& sigma,
    const std::vector<double>& correlation, CholeskyFailure* failure) {
  Require(CheckCorrelation(mean, sigma, correlation), "jointly normal group");
  const std::size_t n = mean.size();
  std::vector<double> lower;
  if (!CholeskyFactorize(correlation, n, &lower, failure)) return std::nullopt;
  std::vector<double> covariance(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      covariance[i * n + j] = sigma[i] * sigma[j] * correlation[i * n + j];
      lower[i * n + j] *= sigma[i];  // L = diag(sigma) L_R
    }
  }
  return JointNormalGroup(std::move(mean), std::move(covariance), std::move(lower));
}

void JointNormalGroup::Draw(std::span<const double> u, std::span<double> x) const {
  const std::size_t n = size();
  if (u.size() != n || x.size() != n) Require("one uniform and one output per input", "Draw");
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = NormalQuantile(u[k]);
  for (std::size_t i = 0; i < n; ++i) {
    double value = mean_[i];
    for (std::size_t k = 0; k <= i; ++k) value += lower_[i * n + k] * z[k];
    x[i] = value;
  }
}

std::vector<double> JointNormalGroup::Draw(std::span<const double> u) const {
  std::vector<double> x(size());
  Draw(u, x);
  return x;
}

DistributionMoments JointNormalGroup::Moments(std::size_t i) const {
  return {mean_[i], covariance_[i * size() + i]};
}

}  // namespace sixdof
