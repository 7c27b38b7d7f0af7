// NLopt adapter: the design problem through NLopt's C++ API, failure conventions as in
// optimization/optimize.h.

#include <nlopt.hpp>

#include <cmath>
#include <memory>
#include <variant>

#include "sixdof/core/error.h"
#include "sixdof/problem/problem_schema.h"
#include "optimization/solver_adapters.h"
#include "sixdof/core/interrupt.h"

namespace sixdof {
namespace {

nlopt::algorithm AlgorithmOf(const std::string& name) {
  if (name == "LD_SLSQP") return nlopt::LD_SLSQP;
  if (name == "LD_MMA") return nlopt::LD_MMA;
  if (name == "LN_COBYLA") return nlopt::LN_COBYLA;
  if (name == "LN_BOBYQA") return nlopt::LN_BOBYQA;
  if (name == "GN_DIRECT_L") return nlopt::GN_DIRECT_L;
  return nlopt::GN_ISRES;
}

bool TakesInequalities(const std::string& a) {
  return a == "LD_SLSQP" || a == "LD_MMA" || a == "LN_COBYLA" || a == "GN_ISRES";
}
bool TakesEqualities(const std::string& a) {
  return a == "LD_SLSQP" || a == "LN_COBYLA" || a == "GN_ISRES";
}

/// Shared by the objective and constraint callbacks of one run.
struct Context {
  DesignProblem* problem = nullptr;
  std::vector<double> scale;
  bool gradient_based = false;
  int start = 0;
  const RecordIteration* record = nullptr;
  int evaluations = 0;
  bool failed = false;
  bool interrupted = false;  ///< SIGINT/SIGTERM: stopped at the best point so far
  std::string failure;
  // Best point evaluated (feasible first), for a forced stop.
  std::vector<double> best_x;
  double best_merit = HUGE_VAL;
  bool best_feasible = false;

  std::vector<double> X(const double* z) const {
    std::vector<double> x(scale.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = z[i] * scale[i];
    return x;
  }
  /// The evaluation at z, or a forced stop for gradient-based algorithms when it fails.
  Evaluation At(const double* z, bool gradient) {
    if (InterruptRequested()) {
      interrupted = true;
      throw nlopt::forced_stop();
    }
    const std::vector<double> x = X(z);
    Evaluation e = problem->Evaluate(x, gradient);
    if (!e.ok && gradient_based) {
      failed = true;
      failure = e.message;
      throw nlopt::forced_stop();
    }
    return e;
  }
};

/// One constraint side: sign * (g_j - bound) / scale <= 0 (or == 0).
struct ConstraintSide {
  Context* context = nullptr;
  std::size_t index = 0;
  double bound = 0.0;
  double sign = 1.0;  ///< +1: g <= bound; -1: g >= bound
};

double Objective(unsigned n, const double* z, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  const Evaluation e = c.At(z, grad != nullptr);
  ++c.evaluations;
  const std::vector<double> x = c.X(z);
  if (!e.ok) {
    if (grad != nullptr) std::fill(grad, grad + n, 0.0);
    return kFailurePenalty;
  }
  if (grad != nullptr) {
    for (unsigned i = 0; i < n; ++i) grad[i] = e.objective_gradient[i] * c.scale[i];
  }
  const double violation = c.problem->MaxViolation(e);
  const bool feasible = violation <= 10.0 * c.problem->spec().solver.constraint_tolerance;
  const double merit = e.objective;
  if ((feasible && (!c.best_feasible || merit < c.best_merit)) ||
      (!feasible && !c.best_feasible && violation < c.best_merit)) {
    c.best_feasible = feasible;
    c.best_merit = feasible ? merit : violation;
    c.best_x = x;
  }
  if (*c.record) (*c.record)(MakeRecord(*c.problem, e, x, c.start, c.evaluations));
  return e.objective;
}

double Constraint(unsigned n, const double* z, double* grad, void* data) {
  const ConstraintSide& s = *static_cast<ConstraintSide*>(data);
  Context& c = *s.context;
  const Evaluation e = c.At(z, grad != nullptr);
  if (!e.ok) {
    if (grad != nullptr) std::fill(grad, grad + n, 0.0);
    return kFailurePenalty;
  }
  const double gs = c.problem->ConstraintScale(s.index);
  if (grad != nullptr) {
    for (unsigned i = 0; i < n; ++i) grad[i] = s.sign * e.constraint_gradients[s.index][i] * c.scale[i] / gs;
  }
  return s.sign * (e.constraints[s.index] - s.bound) / gs;
}

void SetOption(nlopt::opt& opt, const SolverOption& o, const std::string& file) {
  const auto fail = [&](const std::string& expected) {
    std::string value;
    if (const auto* d = std::get_if<double>(&o.value)) value = FormatDouble(*d);
    else if (const auto* l = std::get_if<long>(&o.value)) value = std::to_string(*l);
    else value = QuoteTomlString(std::get<std::string>(o.value));
    throw InputError(InputIssue{file, "solver.options." + o.name, o.line, value, expected});
  };
  if (std::holds_alternative<std::string>(o.value)) fail("a number (NLopt options are numeric)");
  const double v = std::holds_alternative<double>(o.value) ? std::get<double>(o.value)
                                                           : static_cast<double>(std::get<long>(o.value));
  if (o.name == "ftol_rel") opt.set_ftol_rel(v);
  else if (o.name == "ftol_abs") opt.set_ftol_abs(v);
  else if (o.name == "xtol_rel") opt.set_xtol_rel(v);
  else if (o.name == "xtol_abs") opt.set_xtol_abs(v);
  else if (o.name == "maxeval") opt.set_maxeval(static_cast<int>(v));
  else if (o.name == "maxtime") opt.set_maxtime(v);
  else if (o.name == "stopval") opt.set_stopval(v);
  else if (o.name == "population") opt.set_population(static_cast<unsigned>(v));
  else if (o.name == "vector_storage") opt.set_vector_storage(static_cast<unsigned>(v));
  else if (o.name == "initial_step") opt.set_initial_step(v);
  else if (o.name == "seed") nlopt::srand(static_cast<unsigned long>(v));
  else opt.set_param(o.name.c_str(), v);  // algorithm-specific parameters (NLopt 2.7)
}

OptimizationStatus MapResult(nlopt::result r, bool global, long budget, std::string* message) {
  switch (r) {
    case nlopt::SUCCESS: *message = "NLopt: success"; return OptimizationStatus::kConverged;
    case nlopt::STOPVAL_REACHED: *message = "NLopt: stopval reached"; return OptimizationStatus::kConverged;
    case nlopt::FTOL_REACHED: *message = "NLopt: ftol reached"; return OptimizationStatus::kConverged;
    case nlopt::XTOL_REACHED: *message = "NLopt: xtol reached"; return OptimizationStatus::kConverged;
    case nlopt::MAXEVAL_REACHED:
      if (global) {
        *message = "NLopt: evaluation budget of " + std::to_string(budget) +
                   " reached (the stopping rule of a global algorithm)";
        return OptimizationStatus::kConverged;
      }
      *message = "NLopt: maximum number of evaluations (" + std::to_string(budget) + ") reached";
      return OptimizationStatus::kMaxIterations;
    case nlopt::MAXTIME_REACHED: *message = "NLopt: maxtime reached"; return OptimizationStatus::kMaxIterations;
    default: *message = "NLopt: result " + std::to_string(static_cast<int>(r)); return OptimizationStatus::kSolverError;
  }
}

/// The scaled bounds and the tolerances of the file.
void SetBoundsAndTolerances(const DesignProblem& problem, const std::vector<double>& scale, nlopt::opt* o) {
  const std::size_t n = scale.size();
  std::vector<double> lo(n), hi(n);
  const auto lower = problem.LowerBounds(), upper = problem.UpperBounds();
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = std::isfinite(lower[i]) ? lower[i] / scale[i] : -HUGE_VAL;
    hi[i] = std::isfinite(upper[i]) ? upper[i] / scale[i] : HUGE_VAL;
  }
  o->set_lower_bounds(lo);
  o->set_upper_bounds(hi);
  o->set_ftol_rel(problem.spec().solver.tolerance);
  o->set_xtol_rel(problem.spec().solver.tolerance);
}

/// One NLopt constraint per side of every constraint (an equality as one).
std::vector<std::unique_ptr<ConstraintSide>> AddConstraints(const DesignProblem& problem, Context* c,
                                                            nlopt::opt* opt) {
  std::vector<std::unique_ptr<ConstraintSide>> sides;
  const double tol = problem.spec().solver.constraint_tolerance;
  for (std::size_t j = 0; j < static_cast<std::size_t>(problem.num_constraints()); ++j) {
    const std::optional<double> lower = problem.ConstraintLower(j), upper = problem.ConstraintUpper(j);
    if (lower && upper && *lower == *upper) {
      sides.push_back(std::make_unique<ConstraintSide>(ConstraintSide{c, j, *lower, 1.0}));
      opt->add_equality_constraint(Constraint, sides.back().get(), tol);
      continue;
    }
    if (upper) {
      sides.push_back(std::make_unique<ConstraintSide>(ConstraintSide{c, j, *upper, 1.0}));
      opt->add_inequality_constraint(Constraint, sides.back().get(), tol);
    }
    if (lower) {
      sides.push_back(std::make_unique<ConstraintSide>(ConstraintSide{c, j, *lower, -1.0}));
      opt->add_inequality_constraint(Constraint, sides.back().get(), tol);
    }
  }
  return sides;
}

}  // namespace

StartResult RunNlopt(DesignProblem& problem, const std::string& algorithm,
                     const std::vector<double>& x0, int start, const RecordIteration& record) {
  const OptimizationSpec& spec = problem.spec();
  const std::size_t n = x0.size();
  StartResult out;
  out.start = start;
  out.x0 = x0;
  Context c;
  c.problem = &problem;
  c.scale = problem.Scales();
  c.gradient_based = UsesGradient(algorithm);
  c.start = start;
  c.record = &record;

  bool has_equality = false;
  for (const ConstraintSpec& k : spec.constraints) has_equality = has_equality || k.IsEquality();
  const bool constrained = problem.num_constraints() > 0;
  const bool wrap = constrained && (!TakesInequalities(algorithm) || (has_equality && !TakesEqualities(algorithm)));
  const nlopt::algorithm inner_algorithm = AlgorithmOf(algorithm);
  nlopt::opt inner(inner_algorithm, static_cast<unsigned>(n));
  nlopt::opt opt = wrap ? nlopt::opt(has_equality && TakesInequalities(algorithm) ? nlopt::AUGLAG_EQ : nlopt::AUGLAG,
                                     static_cast<unsigned>(n))
                        : inner;
  out.solver = wrap ? "NLopt AUGLAG (augmented Lagrangian) with " + algorithm : "NLopt " + algorithm;

  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = x0[i] / c.scale[i];
  const long budget = spec.solver.max_evaluations.value_or(
      IsGlobalAlgorithm(algorithm) ? 200L * static_cast<long>(n) : spec.solver.max_iterations);
  for (nlopt::opt* o : {&opt, &inner}) SetBoundsAndTolerances(problem, c.scale, o);
  opt.set_maxeval(static_cast<int>(budget));
  if (wrap) inner.set_maxeval(static_cast<int>(budget));
  opt.set_min_objective(Objective, &c);
  std::vector<std::unique_ptr<ConstraintSide>> sides = AddConstraints(problem, &c, &opt);
  nlopt::srand(spec.solver.seed);  // ISRES and the random parts of DIRECT: deterministic
  for (const SolverOption& o : spec.solver.options) SetOption(wrap ? inner : opt, o, spec.source_file);
  if (wrap) opt.set_local_optimizer(inner);

  double f = 0.0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(z, f);
    out.status = MapResult(r, IsGlobalAlgorithm(algorithm), budget, &out.message);
    out.x = c.X(z.data());
  } catch (const nlopt::forced_stop&) {
    out.status = c.interrupted ? OptimizationStatus::kInterrupted : OptimizationStatus::kSimulationFailed;
    out.message = c.interrupted ? "NLopt stopped by SIGINT/SIGTERM"
                                : "NLopt stopped (forced_stop): an evaluation failed: " + c.failure;
    out.x = c.best_x.empty() ? x0 : c.best_x;
  } catch (const nlopt::roundoff_limited&) {
    out.status = OptimizationStatus::kConverged;
    out.message = "NLopt: roundoff limited (no further progress possible at this precision)";
    out.x = c.best_x.empty() ? c.X(z.data()) : c.best_x;
  } catch (const std::exception& e) {
    out.status = OptimizationStatus::kSolverError;
    out.message = std::string("NLopt failed: ") + e.what();
    out.x = c.best_x.empty() ? x0 : c.best_x;
  }
  // Global algorithms report their best point; make sure it is the best we saw.
  if (!c.best_x.empty() && out.status == OptimizationStatus::kConverged && c.best_feasible) {
    const Evaluation at = problem.Evaluate(out.x, false);
    if (!at.ok || at.objective > c.best_merit) out.x = c.best_x;
  }
  out.iterations = c.evaluations;
  out.at_x = problem.Evaluate(out.x, c.gradient_based);
  return out;
}

}  // namespace sixdof
