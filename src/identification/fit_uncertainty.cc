#include "identification/fit_uncertainty.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>
#include <ceres/covariance.h>
#include <ceres/crs_matrix.h>

#include "sixdof/core/format_number.h"

namespace sixdof::internal {
namespace {

/// Below this ratio to the largest singular value of the column-scaled Jacobian a direction
/// of parameter space counts as unobserved (a condition number of J^T J above 1e16).
constexpr double kRankTolerance = 1e-8;
/// A parameter is named as unidentifiable when its component in a near-null direction is at
/// least this fraction of the direction's largest component.
constexpr double kNullComponent = 0.1;

/// See IsInvisible.
constexpr double kInvisibleSensitivity = 1e-6;

}  // namespace

bool IsInvisible(double column_norm, double value) {
  return !(column_norm * std::max(std::abs(value), 1.0) >= kInvisibleSensitivity);
}

Eigen::MatrixXd DenseJacobian(ceres::Problem* problem, const std::vector<double*>& blocks) {
  ceres::Problem::EvaluateOptions options;
  options.parameter_blocks = blocks;
  options.apply_loss_function = true;
  ceres::CRSMatrix crs;
  double cost = 0.0;
  if (!problem->Evaluate(options, &cost, nullptr, nullptr, &crs)) return {};
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k) {
      j(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  return j;
}

namespace {

/// The Jacobian with unit columns (held and invisible parameters zero), its column norms and
/// SVD: the rank test does not depend on the parameters' units.
struct ScaledJacobian {
  Eigen::VectorXd norms;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
};

ScaledJacobian ScaleColumns(const Eigen::MatrixXd& j, const std::vector<double>& scales,
                            const std::vector<double>& values) {
  const int n = static_cast<int>(j.cols());
  Eigen::MatrixXd scaled = j;
  for (int c = 0; c < n; ++c) {
    const std::size_t k = static_cast<std::size_t>(c);
    const bool held = scales[k] == 0.0;
    if (held || IsInvisible(j.col(c).norm() / scales[k], values[k])) scaled.col(c).setZero();
  }
  const Eigen::VectorXd norms = scaled.colwise().norm().transpose();
  for (int c = 0; c < n; ++c) {
    if (norms(c) > 0.0) scaled.col(c) /= norms(c);
  }
  return {norms, Eigen::JacobiSVD<Eigen::MatrixXd>(scaled, Eigen::ComputeThinV)};
}

/// The condition number, and the parameters of zero columns and of near-null directions.
/// True (with the covariance message set) when any is found.
bool FindUnidentifiable(const ScaledJacobian& sj, FitSummary* summary) {
  const int n = static_cast<int>(sj.norms.size());
  const Eigen::VectorXd& s = sj.svd.singularValues();
  const double s_max = s.size() > 0 ? s(0) : 0.0;
  const double s_min = s.size() > 0 ? s(s.size() - 1) : 0.0;
  summary->condition_number = s_min > 0.0 ? s_max / s_min : std::numeric_limits<double>::infinity();
  std::vector<bool> named(static_cast<std::size_t>(n), false);
  for (int c = 0; c < n; ++c) {
    if (!(sj.norms(c) > 0.0)) named[static_cast<std::size_t>(c)] = true;  // the data do not see it at all
  }
  for (int i = 0; i < s.size(); ++i) {
    if (s(i) >= kRankTolerance * s_max) continue;
    const Eigen::VectorXd v = sj.svd.matrixV().col(i);
    const double largest = v.cwiseAbs().maxCoeff();
    for (int c = 0; c < n; ++c) {
      if (std::abs(v(c)) >= kNullComponent * largest) named[static_cast<std::size_t>(c)] = true;
    }
  }
  for (int c = 0; c < n; ++c) {
    if (named[static_cast<std::size_t>(c)]) summary->unidentifiable.push_back(summary->parameters[static_cast<std::size_t>(c)].name);
  }
  if (summary->unidentifiable.empty()) return false;
  std::string names;
  for (const std::string& name : summary->unidentifiable) names += (names.empty() ? "" : ", ") + name;
  summary->covariance_message =
      "rank deficient: the measurements do not determine " + names +
      " (a zero or near-null direction of the Jacobian; condition number " +
      FormatNumber(summary->condition_number) + "); no covariance. Fix or drop one of them, or "
      "add measurements that see them";
  return true;
}

/// The covariance of the solver's variables: ceres::Covariance where its own test accepts
/// the Jacobian, else from the column-scaled SVD.
Eigen::MatrixXd SolverCovariance(ceres::Problem* problem, const std::vector<double*>& blocks,
                                 const Eigen::MatrixXd& j, const ScaledJacobian& sj, int num_threads,
                                 FitSummary* summary) {
  const int n = static_cast<int>(blocks.size());
  // Ceres' own test (DENSE_SVD) is s_min / s_max >= 1e-7 on the Jacobian of the solver's
  // variables, which are scaled at the initial values; it is not asked when it would decline
  // (it would log an error through glog), and the scaled SVD gives the same inverse.
  const Eigen::JacobiSVD<Eigen::MatrixXd> unscaled_svd(j);
  const Eigen::VectorXd& su = unscaled_svd.singularValues();
  const bool ceres_accepts = su(su.size() - 1) >= 1e-6 * su(0);
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.num_threads = num_threads;
  ceres::Covariance covariance(options);
  std::vector<const double*> const_blocks(blocks.begin(), blocks.end());
  if (ceres_accepts && covariance.Compute(const_blocks, problem)) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major(n, n);
    covariance.GetCovarianceMatrix(const_blocks, row_major.data());
    summary->covariance_message = "ceres::Covariance (dense SVD) at the estimates";
    return row_major;
  }
  // J = U S V^T D with D the column norms, so (J^T J)^-1 = D^-1 V S^-2 V^T D^-1.
  const Eigen::VectorXd inv_s2 = sj.svd.singularValues().cwiseInverse().cwiseAbs2();
  const Eigen::MatrixXd v = sj.svd.matrixV();
  Eigen::MatrixXd cov = v * inv_s2.asDiagonal() * v.transpose();
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) cov(a, b) /= sj.norms(a) * sj.norms(b);
  }
  summary->covariance_message =
      "from the column-scaled SVD of the Jacobian at the estimates (the solver variables' "
      "Jacobian is too ill-conditioned for ceres::Covariance's test)";
  return cov;
}

}  // namespace

void ComputeUncertainty(ceres::Problem* problem, const std::vector<double*>& blocks,
                        const std::vector<double>& scales, const std::vector<double>& values,
                        int num_threads, FitSummary* summary) {
  const int n = static_cast<int>(blocks.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (ParameterEstimate& p : summary->parameters) p.std_error = nan;
  summary->covariance_available = false;
  summary->unidentifiable.clear();
  if (summary->observations <= n) {
    summary->covariance_message = "no covariance: " + std::to_string(summary->observations) +
                                  " observations for " + std::to_string(n) + " parameters";
    return;
  }
  const Eigen::MatrixXd j = DenseJacobian(problem, blocks);
  if (j.cols() != n) {
    summary->covariance_message = "no covariance: the Jacobian could not be evaluated at the estimates";
    return;
  }
  const ScaledJacobian sj = ScaleColumns(j, scales, values);
  if (FindUnidentifiable(sj, summary)) return;
  Eigen::MatrixXd cov = SolverCovariance(problem, blocks, j, sj, num_threads, summary);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) cov(a, b) *= scales[static_cast<std::size_t>(a)] * scales[static_cast<std::size_t>(b)];
  }
  summary->covariance = cov;
  summary->correlation = Eigen::MatrixXd(n, n);
  for (int a = 0; a < n; ++a) {
    summary->parameters[static_cast<std::size_t>(a)].std_error = std::sqrt(cov(a, a));
    for (int b = 0; b < n; ++b) {
      summary->correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    }
  }
  summary->covariance_available = true;
}

}  // namespace sixdof::internal
