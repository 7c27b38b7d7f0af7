#include "sixdof/montecarlo/linear_covariance.h"

#include <chrono>
#include <cmath>

#include "sixdof/study/parameter_space.h"

namespace sixdof {
namespace {

using Matrix = std::vector<std::vector<double>>;

Matrix Multiply(const Matrix& a, const Matrix& b) {
  const std::size_t n = a.size(), k = b.size(), m = b.empty() ? 0 : b[0].size();
  Matrix c(n, std::vector<double>(m, 0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t l = 0; l < k; ++l)
      for (std::size_t j = 0; j < m; ++j) c[i][j] += a[i][l] * b[l][j];
  return c;
}

Matrix Transpose(const Matrix& a) {
  Matrix t(a.empty() ? 0 : a[0].size(), std::vector<double>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < a[i].size(); ++j) t[j][i] = a[i][j];
  return t;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// An evaluator of the same request over a subset of the paths, the others fixed at p0.
Evaluator SubsetEvaluator(const Evaluator& full, const std::vector<std::size_t>& subset,
                          const std::vector<double>& p0) {
  std::vector<StudyParameter> parameters;
  for (std::size_t i : subset) parameters.push_back(full.space()[i]);
  return Evaluator(full.SpecAt(p0), ParameterSpace(std::move(parameters)), full.request());
}

}  // namespace

LinearCovariance RunLinearCovariance(const MonteCarloStudy& study) {
  const auto start = std::chrono::steady_clock::now();
  const SampleDesign& design = study.design();
  const Evaluator& evaluator = study.evaluator();
  LinearCovariance out;
  out.inputs = design.Means();
  const std::vector<double> p0 = design.ProblemValues(out.inputs);
  const std::size_t m = study.metrics().size(), paths = p0.size();

  const auto timed = std::chrono::steady_clock::now();
  const PointResult nominal = evaluator.Evaluate(p0, false);
  out.one_simulation_wall_time_s = Seconds(timed);
  out.double_simulations = 1;
  if (!nominal.ok()) {
    out.status = nominal.status;
    out.message = "the nominal point: " + nominal.message;
    return out;
  }
  out.metrics = nominal.metrics;

  // Which paths reach the Jet simulation; the others by central differences.
  std::vector<std::size_t> ad, fd;
  for (std::size_t i = 0; i < paths; ++i) (evaluator.ParameterIsUsed(i, p0) ? ad : fd).push_back(i);
  out.path_method.assign(paths, "ad");
  for (std::size_t i : fd) out.path_method[i] = "central_difference";
  Matrix jp(m, std::vector<double>(paths, 0.0));
  if (!ad.empty()) {
    const Evaluator sub = SubsetEvaluator(evaluator, ad, p0);
    std::vector<double> x;
    for (std::size_t i : ad) x.push_back(p0[i]);
    const PointResult g = sub.Evaluate(x, true);
    out.jet_simulations = sub.jet_simulations();
    if (!g.ok()) {
      out.status = g.status;
      out.message = "the derivatives at the nominal point: " + g.message;
      return out;
    }
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t j = 0; j < ad.size(); ++j) jp[k][ad[j]] = g.gradient[k][j];
  }
  const Matrix t = design.ProblemJacobian(out.inputs);
  const Matrix path_covariance = Multiply(Multiply(t, design.Covariance()), Transpose(t));
  for (std::size_t i : fd) {
    const double sigma = std::sqrt(path_covariance[i][i]);
    const double h = 1e-3 * (sigma > 0.0 ? sigma : std::max(1.0, std::abs(p0[i])));
    std::vector<double> plus = p0, minus = p0;
    plus[i] += h;
    minus[i] -= h;
    const PointResult a = evaluator.Evaluate(plus, false), b = evaluator.Evaluate(minus, false);
    out.double_simulations += 2;
    if (!a.ok() || !b.ok()) {
      out.status = a.ok() ? b.status : a.status;
      out.message = "central difference of " + evaluator.space()[i].name + ": " +
                    (a.ok() ? b.message : a.message);
      return out;
    }
    for (std::size_t k = 0; k < m; ++k) jp[k][i] = (a.metrics[k] - b.metrics[k]) / (2.0 * h);
  }
  out.jacobian = Multiply(jp, t);
  out.covariance = Multiply(Multiply(out.jacobian, design.Covariance()), Transpose(out.jacobian));
  out.status = PointStatus::kOk;
  out.wall_time_s = Seconds(start);
  return out;
}

}  // namespace sixdof
