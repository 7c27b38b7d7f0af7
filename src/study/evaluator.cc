#include "sixdof/study/evaluator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "sixdof/core/error.h"
#include "sixdof/core/scalar.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof {
namespace {

bool Finite(double x) { return std::isfinite(x); }
bool Finite(const Jet& x) { return std::isfinite(x.a); }

/// "the simulation ended (...) at t = ... s, before the measurement at t = ... s".
template <typename T>
std::string EndedBefore(const SimulationResult<T>& result, double t) {
  std::ostringstream msg;
  msg << "the simulation ended (" << ToString(result.status) << ", " << ToString(result.reason)
      << (result.message.empty() ? "" : ": " + result.message) << ") at t = "
      << Value(result.final_sample().time_s) << " s, before the measurement at t = " << t << " s";
  return msg.str();
}

}  // namespace

const char* ToString(PointStatus status) {
  switch (status) {
    case PointStatus::kOk: return "ok";
    case PointStatus::kInvalidPoint: return "invalid_point";
    case PointStatus::kSimulationFailed: return "simulation_failed";
    case PointStatus::kMissingSample: return "missing_sample";
    case PointStatus::kNonFiniteMetric: return "non_finite_metric";
    case PointStatus::kNonFiniteDerivative: return "non_finite_derivative";
    case PointStatus::kError: return "error";
  }
  return "error";
}

Evaluator::Evaluator(ProblemSpec base, ParameterSpace space, EvaluationRequest request)
    : base_(std::move(base)), space_(std::move(space)), request_(std::move(request)) {}

Evaluator::Evaluator(const Evaluator& other)
    : base_(other.base_), space_(other.space_), request_(other.request_) {}

Scenario<double> Evaluator::ScenarioAt(std::span<const double> x) const {
  return BuildScenario<double>(SpecAt(x), space_.Seeds<double>(x));
}

bool Evaluator::ParameterIsUsed(std::size_t i, std::span<const double> x) const {
  ParameterSeeds<Jet> seeds;
  for (const std::string& path : space_[i].paths) seeds.emplace(path, Jet(x[i], 0));
  try {
    BuildScenario<Jet>(SpecAt(x), seeds);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

template <typename T>
void Evaluator::ApplySampling(Scenario<T>* s) const {
  const std::vector<double>& times = request_.sample_times_s;
  if (!times.empty()) {
    s->output.every_s = 0.0;  // only the requested times (plus the first and last sample)
    s->output.every_steps = 0;
    s->output.times_s = times;
    // Nothing after the last time is needed: stop there (the step sequence before it is that
    // of the complete run up to the last, shortened step).
    if (times.back() > Value(s->initial_time_s)) {
      s->termination.time_s = std::min(s->termination.time_s, times.back());
    }
  }
  if (request_.max_steps > 0) {
    s->integrator.max_steps = std::min(s->integrator.max_steps, request_.max_steps);
  }
}

template <typename T>
void Evaluator::Complete(const Scenario<T>& s, const SimulationResult<T>& result,
                         PointRun<T>* run) const {
  run->steps = result.stats.steps;
  const double t0 = Value(s.initial_time_s);
  std::size_t j = 0;
  std::optional<LaunchPoint<T>> launch;  // the first sample's, for the launch-relative columns
  if (!request_.sample_times_s.empty() && !result.samples.empty()) {
    launch = CalcLaunchPoint(s.model, result);
  }
  for (const double t : request_.sample_times_s) {
    const TrajectorySample<T>* sample = nullptr;
    if (t <= t0) {
      if (t == t0) sample = &result.samples.front();
    } else {
      while (j < result.samples.size() && Value(result.samples[j].time_s) < t) ++j;
      if (j < result.samples.size() && Value(result.samples[j].time_s) == t) sample = &result.samples[j];
    }
    if (sample == nullptr) {
      run->status = PointStatus::kMissingSample;
      run->message = EndedBefore(result, t);
      return;
    }
    run->rows.push_back(CalcOutputRow(s.model, *sample, *launch));
  }
  if (!result.ok()) {
    run->status = PointStatus::kSimulationFailed;
    run->message = std::string(ToString(result.status)) + ": " + result.message;
    return;
  }
  if (!request_.metrics.empty()) run->metrics = EvaluateMetrics(request_.metrics, s.model, result);
  for (const T& m : run->metrics) {
    if (!Finite(m)) {
      run->status = PointStatus::kNonFiniteMetric;
      run->message = "a metric is not finite (empty window, or a division by a zero trim angle "
                     "or roll damping)";
      return;
    }
  }
  run->status = PointStatus::kOk;
}

template <typename T>
PointRun<T> Evaluator::Run(std::span<const T> x) const {
  PointRun<T> run;
  try {
    std::vector<double> values(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) values[i] = Value(x[i]);
    const ProblemSpec spec = SpecAt(values);
    if (request_.validate) ValidateProblem(spec);
    // In double the point is in the spec already; seeds carry derivatives (Jet) only, and a
    // path the Jet simulation cannot carry (a wind table) is still a valid double parameter.
    Scenario<T> scenario = BuildScenario<T>(
        spec, std::is_same_v<T, double> ? ParameterSeeds<T>() : space_.Seeds<T>(x));
    ApplySampling(&scenario);
    (std::is_same_v<T, double> ? double_simulations_ : jet_simulations_)
        .fetch_add(1, std::memory_order_relaxed);
    const SimulationResult<T> result = Simulate(scenario);
    Complete(scenario, result, &run);
  } catch (const InputError& error) {
    run.status = PointStatus::kInvalidPoint;
    run.message = error.what();
  } catch (const std::exception& error) {
    run.status = PointStatus::kError;
    run.message = error.what();
  }
  return run;
}

PointResult Evaluator::Evaluate(std::span<const double> x, bool with_gradient) const {
  if (with_gradient) return Gradient(x);
  PointRun<double> run = Run<double>(x);
  PointResult result;
  result.status = run.status;
  result.message = std::move(run.message);
  result.metrics = std::move(run.metrics);
  return result;
}

PointResult Evaluator::Gradient(std::span<const double> x) const {
  const std::size_t n = x.size(), m = request_.metrics.size();
  PointResult result;
  result.gradient.assign(m, std::vector<double>(n, 0.0));
  std::vector<Jet> seeded(n);
  for (std::size_t first = 0; first < std::max<std::size_t>(n, 1); first += kJetSize) {
    const std::size_t last = std::min(n, first + kJetSize);
    for (std::size_t i = 0; i < n; ++i) {
      seeded[i] = i >= first && i < last ? Jet(x[i], static_cast<int>(i - first)) : Jet(x[i]);
    }
    const PointRun<Jet> run = Run<Jet>(seeded);
    if (!run.ok()) {
      result.status = run.status;
      result.message = run.message;
      result.metrics.clear();
      return result;
    }
    if (first == 0) {
      for (const Jet& v : run.metrics) result.metrics.push_back(v.a);
    }
    for (std::size_t k = 0; k < m; ++k) {
      for (std::size_t i = first; i < last; ++i) {
        result.gradient[k][i] = run.metrics[k].v[static_cast<int>(i - first)];
      }
    }
  }
  for (const auto& row : result.gradient) {
    for (double d : row) {
      if (!std::isfinite(d)) {
        result.status = PointStatus::kNonFiniteDerivative;
        result.message = "a derivative is not finite";
        return result;
      }
    }
  }
  result.status = PointStatus::kOk;
  result.has_gradient = true;
  return result;
}

std::vector<PointResult> Evaluator::EvaluateBatch(const std::vector<std::vector<double>>& points,
                                                  bool with_gradient,
                                                  const Executor& executor) const {
  return MapIndexed<PointResult>(executor, points.size(),
                                 [&](std::size_t i) { return Evaluate(points[i], with_gradient); });
}

template PointRun<double> Evaluator::Run<double>(std::span<const double>) const;
template PointRun<Jet> Evaluator::Run<Jet>(std::span<const Jet>) const;

}  // namespace sixdof
