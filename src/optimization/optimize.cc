#include "sixdof/optimization/optimize.h"

#include <chrono>
#include <cmath>
#include <random>

#include "sixdof/core/format_number.h"
#include "sixdof/core/interrupt.h"
#include "optimization/solver_adapters.h"

namespace sixdof {
namespace {

/// Whether a beats b as a final answer: feasible first, then the lower objective, then the
/// smaller violation.
bool Better(const DesignProblem& p, const StartResult& a, const StartResult& b) {
  if (a.at_x.ok != b.at_x.ok) return a.at_x.ok;
  if (!a.at_x.ok) return false;
  const double tol = 10.0 * p.spec().solver.constraint_tolerance;
  const double va = p.MaxViolation(a.at_x), vb = p.MaxViolation(b.at_x);
  const bool fa = va <= tol, fb = vb <= tol;
  if (fa != fb) return fa;
  if (!fa) return va < vb;
  return a.at_x.objective < b.at_x.objective;
}

StartResult RunAlgorithm(DesignProblem& problem, const std::string& algorithm,
                         const std::vector<double>& x0, int start, const RecordIteration& record) {
  if (algorithm == "ipopt") return RunIpopt(problem, x0, start, record);
  return RunNlopt(problem, algorithm, x0, start, record);
}

/// Status corrections that only the problem can see: an answer that violates the
/// constraints, or an unbounded variable that ran away.
void CheckOutcome(const DesignProblem& problem, StartResult* r) {
  if (r->status == OptimizationStatus::kSimulationFailed) return;
  if (InterruptRequested()) {
    r->status = OptimizationStatus::kInterrupted;
    r->message += "; interrupted (signal " + std::to_string(InterruptSignal()) + "): the best point so far";
    return;
  }
  if (!r->at_x.ok) {
    r->status = OptimizationStatus::kSimulationFailed;
    r->message += "; the evaluation at the final point failed: " + r->at_x.message;
    return;
  }
  // A variable that ran more than 1000 scales toward a missing bound: the objective keeps
  // improving in that direction (Ipopt steps there linearly, SLSQP geometrically).
  const auto& vars = problem.spec().variables;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const double move = r->x[i] - r->x0[i];
    const bool open = (move > 0.0 && !std::isfinite(vars[i].upper)) || (move < 0.0 && !std::isfinite(vars[i].lower));
    if ((open && std::abs(move) > 1e3 * vars[i].scale) || r->at_x.objective < -1e20) {
      r->status = OptimizationStatus::kUnbounded;
      r->message += "; " + vars[i].path + " ran from " + FormatNumber(r->x0[i]) + " to " + FormatNumber(r->x[i]) +
                    " toward its missing bound: the objective appears unbounded in that direction "
                    "(give the variable a bound)";
      return;
    }
  }
  const double violation = problem.MaxViolation(r->at_x);
  const double tol = 10.0 * problem.spec().solver.constraint_tolerance;
  if (violation <= tol || r->status == OptimizationStatus::kUnbounded) return;
  if (r->status == OptimizationStatus::kMaxIterations || r->status == OptimizationStatus::kInterrupted) {
    // Stopped by a limit: not a proof that no feasible design exists.
    r->message += "; the constraints are still violated by " + FormatNumber(violation) +
                  " (scaled) at the best point found when the limit was reached";
    return;
  }
  r->status = OptimizationStatus::kInfeasible;
  r->message += "; the constraints are violated by " + FormatNumber(violation) +
                " (scaled) at the best point found: no feasible design within the bounds";
}

}  // namespace

const char* ToString(OptimizationStatus status) {
  switch (status) {
    case OptimizationStatus::kConverged: return "converged";
    case OptimizationStatus::kMaxIterations: return "max_iterations";
    case OptimizationStatus::kInfeasible: return "infeasible";
    case OptimizationStatus::kUnbounded: return "unbounded";
    case OptimizationStatus::kSimulationFailed: return "simulation_failed";
    case OptimizationStatus::kSolverError: return "solver_error";
    case OptimizationStatus::kInterrupted: return "interrupted";
  }
  return "?";
}

IterationRecord MakeRecord(const DesignProblem& problem, const Evaluation& e,
                           const std::vector<double>& x, int start, int iteration) {
  IterationRecord r;
  r.start = start;
  r.iteration = iteration;
  r.objective = problem.UserObjective(e);
  r.constraints = e.constraint_values;
  r.max_violation = problem.MaxViolation(e);
  r.x = x;
  r.simulations = problem.simulations();
  if (e.has_gradient) {
    const std::vector<double> scale = problem.Scales();
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double g = e.objective_gradient[i] * scale[i];
      sum += g * g;
    }
    r.gradient_norm = std::sqrt(sum);
  } else {
    r.gradient_norm = std::nan("");
  }
  return r;
}

std::vector<std::vector<double>> MultistartPoints(const DesignProblem& problem, int count,
                                                  std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto lower = problem.LowerBounds(), upper = problem.UpperBounds(), initial = problem.InitialPoint();
  std::vector<std::vector<double>> points;
  for (int k = 1; k < count; ++k) {
    std::vector<double> x = initial;  // an epigraph variable (unbounded) keeps its initial value
    for (std::size_t i = 0; i < problem.design_size(); ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      x[i] = lower[i] + u * (upper[i] - lower[i]);
    }
    points.push_back(x);
  }
  return points;
}

OptimizationResult Optimize(DesignProblem& problem, const OptimizeCallbacks& callbacks) {
  const auto clock_start = std::chrono::steady_clock::now();
  const SolverSpec& s = problem.spec().solver;
  OptimizationResult result;
  const RecordIteration record = [&](const IterationRecord& r) {
    result.history.push_back(r);
    if (callbacks.on_iteration) callbacks.on_iteration(r);
  };
  std::vector<std::vector<double>> starts = {problem.InitialPoint()};
  for (const auto& x : MultistartPoints(problem, s.multistart, s.seed)) starts.push_back(x);
  result.initial = problem.Evaluate(starts.front(), false);

  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int start = static_cast<int>(k);
    StartResult run = RunAlgorithm(problem, s.algorithm, starts[k], start, record);
    if (!s.polish.empty() && run.at_x.ok && !InterruptRequested()) {
      StartResult polished = RunAlgorithm(problem, s.polish, run.x, start, record);
      polished.x0 = starts[k];
      polished.solver = run.solver + ", polished by " + polished.solver;
      polished.message = run.message + "; polish: " + polished.message;
      polished.iterations += run.iterations;
      run = polished;
    }
    CheckOutcome(problem, &run);
    result.iterations += run.iterations;
    result.starts.push_back(run);
    if (InterruptRequested()) break;  // no further starts
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < result.starts.size(); ++k) {
    if (Better(problem, result.starts[k], result.starts[best])) best = k;
  }
  const StartResult& b = result.starts[best];
  result.best_start = static_cast<int>(best);
  result.status = InterruptRequested() ? OptimizationStatus::kInterrupted : b.status;
  result.message = b.message;
  if (result.starts.size() > 1) {
    result.message += " (best of " + std::to_string(result.starts.size()) + " starts: start " +
                      std::to_string(best) + ")";
  }
  result.solver = b.solver;
  result.x = b.x;
  result.optimum = b.at_x;
  result.simulations = problem.simulations();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace sixdof
