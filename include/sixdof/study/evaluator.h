#pragma once
// The study evaluator: a point of a parameter space -> the simulated flight of the base problem
// with the point written in -> metric values and output rows, with exact derivatives when
// asked. Every study (optimize, fit, measure, and the Monte Carlo) evaluates points here, so a
// point is simulated and a metric computed the same way everywhere.
//
// One evaluation at x (Run<T>):
//   1. the base problem with x written to the parameters' paths (ParameterSpace::Apply),
//   2. ValidateProblem (unless the request says not to): an invalid point is a status,
//   3. BuildScenario<T> with x as seeds of the same paths (T = Jet: derivatives flow),
//   4. the request's sampling: with sample times, samples at exactly those times (and the
//      first and last) and the run ends at the last one (the observation model of a fit),
//   5. Simulate<T>; the request's metrics (study/metrics.h) from the samples, and one output
//      row (trajectory.csv's columns) per sample time.
// Failures are statuses with a message, never exceptions.
//
// Evaluate(x, with_gradient) is the double result with, when asked, the gradient of every
// metric by forward-mode AD: the parameters are seeded in passes of kJetSize, one
// Simulate<Jet> per pass; the values are those of the first pass. The evaluator is const and
// thread-safe: EvaluateBatch runs points on an executor, results in point order.

#include <atomic>
#include <span>
#include <string>
#include <vector>

#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/study/executor.h"
#include "sixdof/study/metrics.h"
#include "sixdof/study/parameter_space.h"

namespace sixdof {

enum class PointStatus {
  kOk,
  kInvalidPoint,         ///< the problem's validation or the build rejected the point
  kSimulationFailed,     ///< the simulation did not complete (step underflow, guard, ...)
  kMissingSample,        ///< the flight ended before a requested sample time
  kNonFiniteMetric,      ///< a metric is NaN or infinite (e.g. an empty window)
  kNonFiniteDerivative,  ///< a derivative is NaN or infinite
  kError,                ///< anything else (message from the exception)
};

const char* ToString(PointStatus status);

/// What every evaluation computes.
struct EvaluationRequest {
  std::vector<MetricSpec> metrics;
  /// Output rows at exactly these times (ascending, each >= the initial time); the run then
  /// samples nothing else (but the first and last state) and stops at the last time.
  std::vector<double> sample_times_s;
  bool validate = true;  ///< ValidateProblem at every point
  long max_steps = 0;    ///< > 0: lowers the problem's step guard (a wild point fails fast)
};

/// One evaluation on the scalar T.
template <typename T>
struct PointRun {
  PointStatus status = PointStatus::kError;
  /// Why not kOk: kInvalidPoint the validation's or build's message; kSimulationFailed
  /// "<status>: <detail>"; kMissingSample when the flight ended; kError the exception's.
  std::string message;
  std::vector<T> metrics;            ///< request.metrics, in order
  std::vector<OutputRow<T>> rows;    ///< at request.sample_times_s (those reached)
  long steps = 0;                    ///< accepted steps of the simulation
  bool ok() const { return status == PointStatus::kOk; }
};

/// One evaluation in double, with the gradient when asked.
struct PointResult {
  PointStatus status = PointStatus::kError;
  std::string message;
  std::vector<double> metrics;
  bool has_gradient = false;
  std::vector<std::vector<double>> gradient;  ///< [metric][parameter]
  bool ok() const { return status == PointStatus::kOk; }
};

class Evaluator {
 public:
  Evaluator(ProblemSpec base, ParameterSpace space, EvaluationRequest request);
  Evaluator(const Evaluator& other);

  const ProblemSpec& base() const { return base_; }
  const ParameterSpace& space() const { return space_; }
  const EvaluationRequest& request() const { return request_; }
  /// Lowers the step guard of later evaluations (not while a batch runs).
  void set_max_steps(long max_steps) { request_.max_steps = max_steps; }

  /// The base problem with x written in.
  ProblemSpec SpecAt(std::span<const double> x) const { return space_.Apply(base_, x); }
  /// The scenario at x, without the request's sampling (for reports); InputError if invalid.
  Scenario<double> ScenarioAt(std::span<const double> x) const;
  /// Whether parameter i reaches the simulation at x (BuildScenario rejects a seed it does
  /// not use: such a parameter would have no effect on the flight).
  bool ParameterIsUsed(std::size_t i, std::span<const double> x) const;

  template <typename T>
  PointRun<T> Run(std::span<const T> x) const;

  PointResult Evaluate(std::span<const double> x, bool with_gradient) const;
  std::vector<PointResult> EvaluateBatch(const std::vector<std::vector<double>>& points,
                                         bool with_gradient, const Executor& executor) const;

  long double_simulations() const { return double_simulations_.load(); }
  long jet_simulations() const { return jet_simulations_.load(); }

 private:
  template <typename T>
  void ApplySampling(Scenario<T>* scenario) const;
  template <typename T>
  void Complete(const Scenario<T>& scenario, const SimulationResult<T>& result,
                PointRun<T>* run) const;
  PointResult Gradient(std::span<const double> x) const;

  ProblemSpec base_;
  ParameterSpace space_;
  EvaluationRequest request_;
  mutable std::atomic<long> double_simulations_{0};
  mutable std::atomic<long> jet_simulations_{0};
};

}  // namespace sixdof
