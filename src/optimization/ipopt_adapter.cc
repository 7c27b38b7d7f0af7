// Ipopt adapter: the design problem as an Ipopt TNLP with dense first derivatives and the
// limited-memory (L-BFGS) Hessian approximation.

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptCalculatedQuantities.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpOrigIpoptNLP.hpp>
#include <coin/IpRegOptions.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpTNLPAdapter.hpp>

#include <cmath>
#include <variant>

#include "sixdof/core/error.h"
#include "sixdof/problem/problem_schema.h"
#include "optimization/solver_adapters.h"
#include "sixdof/core/interrupt.h"

namespace sixdof {
namespace {

constexpr double kIpoptInfinity = 1e19;  // Ipopt's default nlp_lower/upper_bound_inf

class DesignTnlp : public Ipopt::TNLP {
 public:
  DesignTnlp(DesignProblem& problem, const std::vector<double>& x0, int start, const RecordIteration& record)
      : problem_(problem), x0_(x0), scale_(problem.Scales()), start_(start), record_(record) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = problem_.num_constraints();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const auto lower = problem_.LowerBounds(), upper = problem_.UpperBounds();
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(lower[i]) ? lower[i] / scale_[i] : -kIpoptInfinity;
      x_u[i] = std::isfinite(upper[i]) ? upper[i] / scale_[i] : kIpoptInfinity;
    }
    for (Ipopt::Index j = 0; j < m; ++j) {
      const auto row = static_cast<std::size_t>(j);
      const std::optional<double> lower = problem_.ConstraintLower(row), upper = problem_.ConstraintUpper(row);
      const double scale = problem_.ConstraintScale(row);
      g_l[j] = lower ? *lower / scale : -kIpoptInfinity;
      g_u[j] = upper ? *upper / scale : kIpoptInfinity;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) {
      for (Ipopt::Index i = 0; i < n; ++i) x[i] = x0_[i] / scale_[i];
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number& f) override {
    const Evaluation e = problem_.Evaluate(X(n, z), false);
    if (!e.ok) return false;
    f = e.objective;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number* grad) override {
    const Evaluation e = problem_.Evaluate(X(n, z), true);
    if (!e.ok) return false;
    for (Ipopt::Index i = 0; i < n; ++i) grad[i] = e.objective_gradient[i] * scale_[i];
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Evaluation e = problem_.Evaluate(X(n, z), false);
    if (!e.ok) return false;
    for (Ipopt::Index j = 0; j < m; ++j) {
      g[j] = e.constraints[j] / problem_.ConstraintScale(static_cast<std::size_t>(j));
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index j = 0, k = 0; j < m; ++j) {
        for (Ipopt::Index i = 0; i < n; ++i, ++k) {
          rows[k] = j;
          cols[k] = i;
        }
      }
      return true;
    }
    const Evaluation e = problem_.Evaluate(X(n, z), true);
    if (!e.ok) return false;
    for (Ipopt::Index j = 0, k = 0; j < m; ++j) {
      const double gs = problem_.ConstraintScale(static_cast<std::size_t>(j));
      for (Ipopt::Index i = 0; i < n; ++i, ++k) values[k] = e.constraint_gradients[j][i] * scale_[i] / gs;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* z,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_final_ = X(n, z);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    iterations_ = iter;
    if (InterruptRequested()) return false;  // USER_REQUESTED_STOP: the current iterate
    if (mode != Ipopt::RegularMode || ip_cq == nullptr || ip_data == nullptr) return true;
    auto* orig = dynamic_cast<Ipopt::OrigIpoptNLP*>(Ipopt::GetRawPtr(ip_cq->GetIpoptNLP()));
    auto* adapter = orig != nullptr ? dynamic_cast<Ipopt::TNLPAdapter*>(Ipopt::GetRawPtr(orig->nlp())) : nullptr;
    if (adapter == nullptr) return true;
    std::vector<double> z(scale_.size());
    adapter->ResortX(*ip_data->curr()->x(), z.data());
    const std::vector<double> x = X(static_cast<Ipopt::Index>(z.size()), z.data());
    const Evaluation e = problem_.Evaluate(x, true);  // cached: the iterate was just evaluated
    if (e.ok) last_good_x_ = x;
    if (e.ok && record_) record_(MakeRecord(problem_, e, x, start_, iter));
    return true;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const std::vector<double>& x_final() const { return x_final_; }
  /// The last accepted iterate whose evaluation succeeded (empty if none).
  const std::vector<double>& last_good_x() const { return last_good_x_; }
  int iterations() const { return iterations_; }

 private:
  std::vector<double> X(Ipopt::Index n, const Ipopt::Number* z) const {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = z[i] * scale_[i];
    return x;
  }

  DesignProblem& problem_;
  std::vector<double> x0_;
  std::vector<double> scale_;
  int start_;
  const RecordIteration& record_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  std::vector<double> x_final_;
  std::vector<double> last_good_x_;
  int iterations_ = 0;
};

void SetOptions(Ipopt::IpoptApplication& app, const OptimizationSpec& spec) {
  const SolverSpec& s = spec.solver;
  Ipopt::OptionsList& o = *app.Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetNumericValue("tol", s.tolerance);
  // The objective comes from a simulation: accept a point that is good to 100 x tol after 5
  // such iterations rather than fight round-off for the last digits.
  o.SetNumericValue("acceptable_tol", 100.0 * s.tolerance);
  o.SetIntegerValue("acceptable_iter", 5);
  o.SetNumericValue("constr_viol_tol", s.constraint_tolerance);
  o.SetIntegerValue("max_iter", s.max_iterations);
  std::vector<InputIssue> issues;
  for (const SolverOption& option : s.options) {
    // Looked up first, so that an unknown option is our message, not Ipopt's console line.
    const Ipopt::SmartPtr<const Ipopt::RegisteredOption> known = app.RegOptions()->GetOption(option.name);
    bool ok = false;
    std::string value;
    if (const auto* d = std::get_if<double>(&option.value)) {
      value = FormatDouble(*d);
      ok = Ipopt::IsValid(known) && known->Type() == Ipopt::OT_Number && o.SetNumericValue(option.name, *d);
    } else if (const auto* l = std::get_if<long>(&option.value)) {
      value = std::to_string(*l);
      ok = Ipopt::IsValid(known) &&
           (known->Type() == Ipopt::OT_Integer ? o.SetIntegerValue(option.name, static_cast<Ipopt::Index>(*l))
            : known->Type() == Ipopt::OT_Number ? o.SetNumericValue(option.name, static_cast<double>(*l))
                                                : false);
    } else {
      const std::string& text = std::get<std::string>(option.value);
      value = QuoteTomlString(text);
      ok = Ipopt::IsValid(known) && known->Type() == Ipopt::OT_String && o.SetStringValue(option.name, text);
    }
    if (!ok) {
      issues.push_back({spec.source_file, "solver.options." + option.name, option.line, value,
                        Ipopt::IsValid(known)
                            ? "a valid value for this Ipopt option (" + known->ShortDescription() + ")"
                            : "an Ipopt option name (see the Ipopt options reference, e.g. tol, "
                              "max_iter, mu_strategy, limited_memory_max_history)"});
    }
  }
  if (!issues.empty()) throw InputError(issues);
}

OptimizationStatus MapStatus(Ipopt::SolverReturn s, std::string* message) {
  switch (s) {
    case Ipopt::SUCCESS: *message = "Ipopt: optimal solution found"; return OptimizationStatus::kConverged;
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      *message = "Ipopt: solved to the acceptable level (acceptable_tol)";
      return OptimizationStatus::kConverged;
    case Ipopt::LOCAL_INFEASIBILITY:
      *message = "Ipopt: converged to a point of local infeasibility (the constraints cannot be met)";
      return OptimizationStatus::kInfeasible;
    case Ipopt::DIVERGING_ITERATES:
      *message = "Ipopt: iterates diverging (the objective is unbounded below along an unbounded variable)";
      return OptimizationStatus::kUnbounded;
    case Ipopt::MAXITER_EXCEEDED: *message = "Ipopt: maximum number of iterations exceeded"; return OptimizationStatus::kMaxIterations;
    case Ipopt::CPUTIME_EXCEEDED: *message = "Ipopt: maximum CPU time exceeded"; return OptimizationStatus::kMaxIterations;
    case Ipopt::RESTORATION_FAILURE:
      *message = "Ipopt: restoration phase failed (no feasible step found)";
      return OptimizationStatus::kSolverError;
    case Ipopt::STOP_AT_TINY_STEP:
      *message = "Ipopt: search direction became too small";
      return OptimizationStatus::kSolverError;
    case Ipopt::INVALID_NUMBER_DETECTED:
      *message = "Ipopt: an evaluation failed where Ipopt cannot cut back (at its starting point, "
                 "which bound_push moves to >= 1 % of the range inside the bounds, or in a derivative)";
      return OptimizationStatus::kSimulationFailed;
    case Ipopt::ERROR_IN_STEP_COMPUTATION: *message = "Ipopt: error in step computation"; return OptimizationStatus::kSolverError;
    case Ipopt::USER_REQUESTED_STOP: *message = "Ipopt: stopped by SIGINT/SIGTERM"; return OptimizationStatus::kInterrupted;
    default: *message = "Ipopt: internal error (status " + std::to_string(static_cast<int>(s)) + ")"; return OptimizationStatus::kSolverError;
  }
}

}  // namespace

StartResult RunIpopt(DesignProblem& problem, const std::vector<double>& x0, int start,
                     const RecordIteration& record) {
  StartResult out;
  out.start = start;
  out.solver = "Ipopt 3.11 (interior point, limited-memory Hessian)";
  out.x0 = x0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(true);
  SetOptions(*app, problem.spec());
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = OptimizationStatus::kSolverError;
    out.message = "Ipopt failed to initialize";
    out.x = x0;
    out.at_x = problem.Evaluate(x0, true);
    return out;
  }
  const Evaluation first = problem.Evaluate(x0, true);
  if (!first.ok) {
    out.status = OptimizationStatus::kSimulationFailed;
    out.message = "evaluation at the starting point failed: " + first.message;
    out.x = x0;
    out.at_x = first;
    return out;
  }
  Ipopt::SmartPtr<DesignTnlp> tnlp = new DesignTnlp(problem, x0, start, record);
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp)));
  out.status = MapStatus(tnlp->status(), &out.message);
  out.x = tnlp->x_final().empty() ? x0 : tnlp->x_final();
  out.iterations = tnlp->iterations();
  out.at_x = problem.Evaluate(out.x, true);
  if (!out.at_x.ok) {  // report a design that flies: the last good iterate, else the start
    out.x = tnlp->last_good_x().empty() ? x0 : tnlp->last_good_x();
    out.at_x = problem.Evaluate(out.x, true);
    if (out.status != OptimizationStatus::kSimulationFailed) {
      out.status = OptimizationStatus::kSimulationFailed;
      out.message += "; the evaluation at Ipopt's final point failed";
    }
  }
  return out;
}

}  // namespace sixdof
