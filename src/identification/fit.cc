#include "sixdof/identification/fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include <ceres/ceres.h>

#include "sixdof/core/format_number.h"
#include "sixdof/core/interrupt.h"
#include "sixdof/core/scalar.h"
#include "sixdof/identification/observation_model.h"
#include "sixdof/problem/problem_schema.h"
#include "identification/fit_identifiability.h"
#include "identification/fit_residuals.h"
#include "identification/fit_uncertainty.h"

namespace sixdof {
namespace {

using internal::Block;

/// Relative change of the estimated sigmas below which the re-solves stop.
constexpr double kSigmaSettled = 1e-3;
/// Step budget of a residual evaluation: this many times the steps at the initial values (plus
/// a margin), so that a wild trial point fails fast (the solver then shortens its step).
constexpr long kStepBudgetFactor = 20;
constexpr long kStepBudgetMargin = 2000;

class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(std::function<void(const std::string&)> log, const int* solve)
      : log_(std::move(log)), solve_(solve) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "fit: solve %d iteration %3d: cost %.9e  change %+.3e  |gradient| %.3e  "
                  "|step| %.3e  radius %.2e%s  %.2f s",
                  *solve_, s.iteration, s.cost, s.cost_change, s.gradient_max_norm, s.step_norm,
                  s.trust_region_radius, s.step_is_successful ? "" : "  (rejected)",
                  s.cumulative_time_in_seconds);
    try {  // a callback of the solver: nothing may escape
      log_(line);
    } catch (...) {
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::function<void(const std::string&)> log_;
  const int* solve_;
};

/// Ends the solve at the current iterate when SIGINT/SIGTERM arrived (core/interrupt.h).
class InterruptCallback : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return InterruptRequested() ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }
};

ceres::Solver::Options SolverOptions(const FitOptions& o) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type =
      o.solver == FitSolver::kDogleg ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = o.function_tolerance;
  options.gradient_tolerance = o.gradient_tolerance;
  options.parameter_tolerance = o.parameter_tolerance;
  options.num_threads = o.num_threads;
  // With bounds Ceres follows every trust-region step by a projected line search; with its
  // default cubic interpolation each trial point would also cost a Jacobian (a Jet simulation
  // per pass of four parameters); quadratic interpolation needs cost values only.
  options.line_search_interpolation_type = ceres::QUADRATIC;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

/// Sets each variable's scale to 1 / (column norm of the Jacobian at the initial values), then
/// the bounds in the scaled variables. A failed evaluation keeps scale 1. A parameter the data
/// do not see (internal::IsInvisible: only round-off, or nothing, depends on it) gets scale 0:
/// it stays at its initial value, its Jacobian column is exactly zero and the covariance step
/// reports it; otherwise the solver would wander along it.
void ScaleVariables(ceres::Problem* problem, const std::vector<double*>& pointers,
                    const FitSpec& spec, const std::vector<ParameterEstimate>& names,
                    std::vector<Block>* blocks) {
  const Eigen::MatrixXd j = internal::DenseJacobian(problem, pointers);
  const bool have_jacobian = j.cols() == static_cast<Eigen::Index>(blocks->size());
  for (std::size_t i = 0; i < blocks->size(); ++i) {
    Block& b = (*blocks)[i];
    if (!have_jacobian) continue;
    const double norm = j.col(static_cast<Eigen::Index>(i)).norm();
    if (internal::IsInvisible(norm, b.map.offset)) {
      b.map.scale = 0.0;
      if (spec.options.log) {
        spec.options.log("warning: " + names[i].name + " has no effect on the residuals (|dr/dp| = " +
                         FormatNumber(norm) + "): held at its initial value, reported as unidentifiable");
      }
      continue;
    }
    if (std::isfinite(norm)) b.map.scale = 1.0 / norm;
    const FitParameter& param = spec.parameters[static_cast<std::size_t>(b.parameter)];
    if (param.lower) problem->SetParameterLowerBound(&b.x, 0, (*param.lower - b.map.offset) / b.map.scale);
    if (param.upper) problem->SetParameterUpperBound(&b.x, 0, (*param.upper - b.map.offset) / b.map.scale);
  }
}

/// One fit: the parameter blocks, the flights' evaluators and observations, the Ceres
/// problem, and the summary being filled.
class FitRun {
 public:
  explicit FitRun(const FitSpec& spec) : spec_(spec), log_(spec.options.log) {}

  FitSummary Run() {
    const auto start = std::chrono::steady_clock::now();
    MakeBlocks();
    SetUpFlights();
    BuildProblem();
    ScaleVariables(&problem_, pointers_, spec_, summary_.parameters, &blocks_);
    const ceres::Solver::Summary ceres_summary = Solve();
    Collect(ceres_summary);
    summary_.simulations = log_.simulations();
    summary_.failed_evaluations = log_.failures();
    summary_.first_failure = log_.first_failure();
    summary_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(summary_);
  }

 private:
  int flights() const { return static_cast<int>(spec_.flights.size()); }

  /// Parameter blocks, in the order of the estimates: shared ones once, per-flight ones per flight.
  void MakeBlocks() {
    for (std::size_t p = 0; p < spec_.parameters.size(); ++p) {
      const FitParameter& param = spec_.parameters[p];
      const int copies = param.per_flight ? flights() : 1;
      for (int f = 0; f < copies; ++f) {
        const double initial = param.initial[param.initial.size() == 1 ? 0 : static_cast<std::size_t>(f)];
        blocks_.push_back({static_cast<int>(p), param.per_flight ? f : -1, {initial, 1.0}, 0.0});
        ParameterEstimate e;
        e.path = param.path;
        e.paths = param.paths;
        e.flight = param.per_flight ? spec_.flights[static_cast<std::size_t>(f)].name : "";
        e.name = EstimateName(param, e.flight);
        e.initial = initial;
        e.lower = param.lower;
        e.upper = param.upper;
        e.max_std_error = param.max_std_error;
        summary_.parameters.push_back(e);
      }
    }
    for (Block& b : blocks_) pointers_.push_back(&b.x);
    summary_.parameter_count = static_cast<int>(blocks_.size());
  }

  /// Observations and evaluator per flight; the step budget from a run at the initial values.
  void SetUpFlights() {
    evaluators_.reserve(spec_.flights.size());  // the functors keep pointers to them
    for (int f = 0; f < flights(); ++f) {
      const FitFlight& flight = spec_.flights[static_cast<std::size_t>(f)];
      observations_.push_back(MakeFlightObservations(flight));
      evaluators_.push_back(MakeFlightEvaluator(flight.problem, internal::FlightSpace(spec_, blocks_, f),
                                                observations_.back().times_s));
      const PointRun<double> run = evaluators_.back().Run<double>(internal::FlightValues(blocks_, f));
      if (run.ok()) evaluators_.back().set_max_steps(kStepBudgetFactor * run.steps + kStepBudgetMargin);
    }
    for (const FlightObservations& obs : observations_) {
      summary_.observations += static_cast<long>(obs.entries.size());
      for (const ObservationGroup& g : obs.groups) any_unknown_sigma_ |= g.any_estimated;
    }
  }

  /// One residual block per flight over the blocks that apply to it.
  void BuildProblem() {
    for (Block& b : blocks_) problem_.AddParameterBlock(&b.x, 1);
    for (int f = 0; f < flights(); ++f) {
      std::vector<const ParameterMap*> maps;
      std::vector<double*> flight_blocks;
      for (Block& b : blocks_) {
        if (b.flight >= 0 && b.flight != f) continue;
        maps.push_back(&b.map);
        flight_blocks.push_back(&b.x);
      }
      const std::size_t i = static_cast<std::size_t>(f);
      auto* functor = new FlightResidual(&spec_.flights[i], &evaluators_[i], maps, &observations_[i],
                                         spec_.options.loss, spec_.options.loss_scale, &log_);
      auto* cost = new ceres::DynamicAutoDiffCostFunction<FlightResidual, kJetSize>(functor);
      for (std::size_t k = 0; k < flight_blocks.size(); ++k) cost->AddParameterBlock(1);
      cost->SetNumResiduals(functor->num_residuals());
      problem_.AddResidualBlock(cost, nullptr, flight_blocks);
    }
  }

  /// Solves; with sigmas to estimate, re-estimates them and solves again until they settle.
  ceres::Solver::Summary Solve() {
    const FitOptions& options = spec_.options;
    ceres::Solver::Options solver_options = SolverOptions(options);
    int solve = 0;
    ProgressCallback progress(options.progress ? options.progress : options.log, &solve);
    if (options.progress || options.log) solver_options.callbacks.push_back(&progress);
    InterruptCallback interrupt;
    solver_options.callbacks.push_back(&interrupt);
    const int max_solves = any_unknown_sigma_ ? std::max(1, options.sigma_iterations) : 1;
    ceres::Solver::Summary ceres_summary;
    for (solve = 1; solve <= max_solves; ++solve) {
      ceres::Solve(solver_options, &problem_, &ceres_summary);
      if (solve == 1) summary_.initial_cost = ceres_summary.initial_cost;
      summary_.solves = solve;
      if (!any_unknown_sigma_ || ceres_summary.termination_type == ceres::FAILURE ||
          InterruptRequested()) {
        break;
      }
      const double change = internal::UpdateEstimatedSigmas(evaluators_, blocks_, &observations_,
                                                            summary_.observations, summary_.parameter_count);
      if (change < 0.0) {
        sigma_status_ = "; the simulation failed while re-estimating sigma";
        break;
      }
      if (options.log) options.log("fit: re-estimated sigma (largest relative change " + FormatNumber(change) + ")");
      if (change < kSigmaSettled) break;
      if (solve == max_solves) {
        sigma_status_ = "; the estimated sigmas had not settled after " + std::to_string(max_solves) +
                        " solves (last relative change " + FormatNumber(change) + ")";
      }
    }
    return ceres_summary;
  }

  /// Estimates, covariance, residual statistics and the fitted problems into the summary.
  void Collect(const ceres::Solver::Summary& ceres_summary) {
    summary_.termination = ceres::TerminationTypeToString(ceres_summary.termination_type);
    summary_.message = ceres_summary.message + sigma_status_;
    summary_.converged = ceres_summary.termination_type == ceres::CONVERGENCE;
    if (InterruptRequested()) {
      summary_.termination = "INTERRUPTED";
      summary_.message = "interrupted by signal " + std::to_string(InterruptSignal()) +
                         ": the estimates are the last iterate (" + summary_.message + ")";
      summary_.converged = false;
    }
    summary_.iterations = std::max(0, static_cast<int>(ceres_summary.iterations.size()) - 1);
    summary_.final_cost = ceres_summary.final_cost;
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      ParameterEstimate& e = summary_.parameters[i];
      e.estimate = blocks_[i].value();
      const auto near = [&](double bound) {
        return std::abs(e.estimate - bound) <= 1e-9 * std::max(1.0, std::abs(bound));
      };
      e.at_bound = (e.lower && near(*e.lower)) || (e.upper && near(*e.upper));
    }
    if (ceres_summary.termination_type != ceres::FAILURE) {
      std::vector<double> scales, values;
      for (const Block& b : blocks_) {
        scales.push_back(b.map.scale);
        values.push_back(b.value());
      }
      internal::ComputeUncertainty(&problem_, pointers_, scales, values, spec_.options.num_threads, &summary_);
      internal::FillResiduals(spec_, evaluators_, blocks_, observations_, &summary_);
    } else {
      summary_.covariance_message = "no covariance: the solver failed";
    }
    summary_.sigma_note =
        internal::SigmaNote(observations_, spec_, summary_.reduced_chi_square, &summary_.sigma_estimated);
    for (const ParameterEstimate& e : summary_.parameters) {
      if (e.at_bound) summary_.sigma_note += "; " + e.name + " is at a bound, its standard error is not meaningful";
    }
    internal::AssessIdentifiability(spec_.options, &summary_);
    for (int f = 0; f < flights(); ++f) {
      summary_.fitted_problems.push_back(
          evaluators_[static_cast<std::size_t>(f)].SpecAt(internal::FlightValues(blocks_, f)));
    }
  }

  const FitSpec& spec_;
  FitSummary summary_;
  EvaluationLog log_;
  std::vector<Block> blocks_;
  std::vector<double*> pointers_;
  std::vector<FlightObservations> observations_;
  std::vector<Evaluator> evaluators_;
  ceres::Problem problem_;
  bool any_unknown_sigma_ = false;
  std::string sigma_status_;
};

}  // namespace

FitSummary Fit(const FitSpec& spec) {
  if (spec.flights.empty() || spec.parameters.empty()) {
    throw std::invalid_argument("Fit: a fit needs at least one flight and one parameter");
  }
  return FitRun(spec).Run();
}

}  // namespace sixdof
