#pragma once
// Distributions of the dispersed inputs of a Monte Carlo analysis. Every draw is an inverse
// transform of uniforms u in (0, 1) (montecarlo/philox.h): a pure function of u, one uniform
// per scalar, so a sample's inputs depend only on its uniforms and a draw is monotone in u
// (for antithetic or stratified use). Each distribution also gives its mean and variance in
// closed form, for the linear covariance analysis.
//
// Parameters are checked by the problem validator with the CheckParameters functions below
// (each returns "" when the parameters are valid, else what would have been accepted, for an
// InputIssue's `expected`); a constructor given parameters that fail the check is a broken
// invariant and aborts. Matrices are n x n, row-major, in std::vector<double>.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sixdof {

/// Mean and variance of one scalar input.
struct DistributionMoments {
  double mean = 0.0;
  double variance = 0.0;
};

/// Normal(mean, sigma^2); sigma = 0 is allowed (the input is fixed at the mean).
class NormalDistribution {
 public:
  /// "" when mean is finite and sigma finite and >= 0, else the expectation not met.
  static std::string CheckParameters(double mean, double sigma);
  /// Requires CheckParameters(mean, sigma) == "".
  NormalDistribution(double mean, double sigma);
  /// mean + sigma NormalQuantile(u), u in (0, 1).
  double Draw(double u) const;
  /// {mean, sigma^2}.
  DistributionMoments Moments() const;

 private:
  double mean_;
  double sigma_;
};

/// Normal(mean, sigma^2) restricted to [lower, upper] (either bound may be infinite). With
/// a = (lower - mean) / sigma and b = (upper - mean) / sigma, the draw inverts the CDF on
/// [Phi(a), Phi(b)]; when a > 0 (the interval lies in the upper tail) it inverts the upper
/// tail Q = 1 - Phi on [Q(b), Q(a)] instead, so that Q(a) keeps full relative precision
/// (Phi(8) is 1 to double precision, Q(8) = 6.2e-16 is not 0). Both forms mix the end
/// probabilities as (1 - u) P_a + u P_b, with no cancellation.
/// Accuracy: the draw is the exact inverse to the relative accuracy of NormalCdf and
/// NormalQuantile (about 1e-15 on the probabilities), i.e. an error in x of about
/// 1e-15 sigma / max(1, |z|) for one-sided truncation at any |a| <= 37; for a narrow interval
/// far out in a tail (width w sigma at distance |a| > 1) the mixing probabilities differ by
/// only about |a| w of their size, which costs that factor in relative accuracy.
/// Draws are clamped to [lower, upper].
class TruncatedNormalDistribution {
 public:
  /// "" when mean is finite, sigma finite and > 0, lower < upper (infinite allowed, NaN not)
  /// and the interval comes within 37 sigma of the mean (beyond, its probability underflows).
  static std::string CheckParameters(double mean, double sigma, double lower, double upper);
  /// Requires CheckParameters(mean, sigma, lower, upper) == "".
  TruncatedNormalDistribution(double mean, double sigma, double lower, double upper);
  /// The u-quantile of the truncated distribution, in [lower, upper].
  double Draw(double u) const;
  /// P(X <= x) of the truncated distribution (0 below lower, 1 above upper).
  double Cdf(double x) const;
  /// Closed form with lambda_a = phi(a) / Z, lambda_b = phi(b) / Z, Z = Phi(b) - Phi(a):
  /// mean + sigma (lambda_a - lambda_b) and sigma^2 (1 + a lambda_a - b lambda_b -
  /// (lambda_a - lambda_b)^2) (a phi(a) = 0 at an infinite bound). The mean is accurate to
  /// about 1e-15 relative. In a far tail the variance (about 1 / a^2) is a difference of
  /// terms of size a^2, so the 1e-15 of lambda becomes about 1e-15 a^4 relative (against
  /// 50-digit arithmetic: 7e-13 at a = 8, 3e-11 at a = 20, 5e-9 at a = 36.9).
  DistributionMoments Moments() const;

 private:
  double mean_, sigma_, lower_, upper_;
  double a_, b_;       ///< standardized bounds
  bool upper_tail_;    ///< a > 0: p_a_, p_b_ are Q(a), Q(b); else Phi(a), Phi(b)
  double p_a_, p_b_;
};

/// Uniform on [lower, upper]; lower = upper is allowed (the input is fixed).
class UniformDistribution {
 public:
  /// "" when lower and upper are finite, lower <= upper and upper - lower is finite.
  static std::string CheckParameters(double lower, double upper);
  /// Requires CheckParameters(lower, upper) == "".
  UniformDistribution(double lower, double upper);
  /// lower + u (upper - lower), in [lower, upper].
  double Draw(double u) const;
  /// {(lower + upper) / 2, (upper - lower)^2 / 12}.
  DistributionMoments Moments() const;

 private:
  double lower_;
  double upper_;
};

/// A choice among values with weights (not necessarily normalized): value k with
/// probability weight_k / total.
class DiscreteDistribution {
 public:
  /// "" when there is at least one value, as many weights as values, all finite, weights
  /// >= 0 and not all zero.
  static std::string CheckParameters(const std::vector<double>& values,
                                     const std::vector<double>& weights);
  /// Requires CheckParameters(values, weights) == "".
  DiscreteDistribution(std::vector<double> values, const std::vector<double>& weights);
  /// The smallest k with (weight_0 + ... + weight_k) / total > u (a zero weight is never
  /// chosen).
  std::size_t DrawIndex(double u) const;
  /// values[DrawIndex(u)].
  double Draw(double u) const;
  /// Weighted mean and variance of the values.
  DistributionMoments Moments() const;
  /// The values, in the order given.
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> values_;
  std::vector<double> cumulative_;  ///< partial sums / total; the last is exactly 1
  std::vector<double> weights_;     ///< the weights as given
};

/// Any one-scalar distribution.
using ScalarDistribution = std::variant<NormalDistribution, TruncatedNormalDistribution,
                                        UniformDistribution, DiscreteDistribution>;

/// The draw of `distribution` at the uniform u.
double Draw(const ScalarDistribution& distribution, double u);

/// The closed-form mean and variance of `distribution`.
DistributionMoments Moments(const ScalarDistribution& distribution);

/// Where a Cholesky factorization stopped: the first pivot d_k = a_kk - sum_{j<k} L_kj^2
/// that is not > 0 (or is NaN).
struct CholeskyFailure {
  std::size_t pivot = 0;  ///< 0-based row of the failing pivot
  double value = 0.0;     ///< the pivot d_k
  /// "<what> not positive definite (pivot k = value)", k counted from 1 as a user reads the
  /// matrix, value with 6 significant digits.
  std::string Message(std::string_view what = "covariance") const;
};

/// Cholesky factor of the symmetric n x n matrix `a` (only its lower triangle is read):
/// on success *lower holds L (row-major, zero above the diagonal) with L L^T = a, and true
/// is returned; on failure (a not positive definite) *failure says where, *lower is left
/// unspecified, and false is returned. Requires a.size() == n * n; `failure` may be null.
bool CholeskyFactorize(std::span<const double> a, std::size_t n, std::vector<double>* lower,
                       CholeskyFailure* failure);

/// A group of jointly normal inputs x = mean + L z, z_k = NormalQuantile(u_k), with L the
/// Cholesky factor of the covariance, computed once. Positive definite only: a perfect
/// correlation or a zero sigma inside a group is refused (leave such an input out of the
/// group).
class JointNormalGroup {
 public:
  /// "" when mean, sigma and correlation have sizes n, n, n*n (n >= 1), all finite, sigma >
  /// 0, correlation symmetric (to 1e-12) with unit diagonal and off-diagonal in [-1, 1].
  static std::string CheckCorrelation(const std::vector<double>& mean,
                                      const std::vector<double>& sigma,
                                      const std::vector<double>& correlation);
  /// "" when mean and covariance have sizes n and n*n (n >= 1), all finite, covariance
  /// symmetric (to 1e-12 relative to its largest diagonal entry).
  static std::string CheckCovariance(const std::vector<double>& mean,
                                     const std::vector<double>& covariance);

  /// Requires CheckCovariance(mean, covariance) == "". The group, or std::nullopt with
  /// *failure (if not null) set when the covariance is not positive definite.
  static std::optional<JointNormalGroup> FromCovariance(std::vector<double> mean,
                                                        std::vector<double> covariance,
                                                        CholeskyFailure* failure);
  /// Requires CheckCorrelation(mean, sigma, correlation) == "". The correlation matrix
  /// itself is factored (L = diag(sigma) L_R), so a failure's pivot value refers to it.
  static std::optional<JointNormalGroup> FromCorrelation(std::vector<double> mean,
                                                         const std::vector<double>& sigma,
                                                         const std::vector<double>& correlation,
                                                         CholeskyFailure* failure);

  /// Number of inputs n in the group.
  std::size_t size() const { return mean_.size(); }
  /// x = mean + L z from n uniforms (u.size() == x.size() == size()).
  void Draw(std::span<const double> u, std::span<double> x) const;
  /// The same, returning x.
  std::vector<double> Draw(std::span<const double> u) const;
  /// {mean_i, covariance_ii} of input i.
  DistributionMoments Moments(std::size_t i) const;
  /// The mean vector.
  const std::vector<double>& mean() const { return mean_; }
  /// The covariance matrix (n x n, row-major): as given, or sigma_i sigma_j rho_ij.
  const std::vector<double>& covariance() const { return covariance_; }
  /// The Cholesky factor L (n x n, row-major, zero above the diagonal).
  const std::vector<double>& cholesky_factor() const { return lower_; }

 private:
  JointNormalGroup(std::vector<double> mean, std::vector<double> covariance,
                   std::vector<double> lower);
  std::vector<double> mean_;
  std::vector<double> covariance_;
  std::vector<double> lower_;
};

}  // namespace sixdof
