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
#include "sixdof/core/scalar.h"
#include "sixdof/identification/observation_model.h"
#include "sixdof/problem/problem_schema.h"
#include "identification/fit_uncertainty.h"

namespace sixdof {
namespace {

/// Relative change of the estimated sigmas below which the re-solves stop.
constexpr double kSigmaSettled = 1e-3;
/// Step budget of a residual evaluation: this many times the steps at the initial values (plus
/// a margin), so that a wild trial point fails fast (the solver then shortens its step).
constexpr long kStepBudgetFactor = 20;
constexpr long kStepBudgetMargin = 2000;

/// One Ceres parameter block (size 1): a fit parameter, for all flights or for one.
struct Block {
  int parameter = 0;
  int flight = -1;  ///< -1: shared
  ParameterMap map;  ///< value = map.offset + map.scale * x
  double x = 0.0;    ///< the solver's variable
  double value() const { return map.offset + map.scale * x; }
};

class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const std::function<void(const std::string&)>& log, const int* solve)
      : log_(log), solve_(solve) {}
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
  const std::function<void(const std::string&)>& log_;
  const int* solve_;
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

/// The parameter space of flight f: the blocks that apply to it (shared ones and its own),
/// in block order.
ParameterSpace FlightSpace(const FitSpec& spec, const std::vector<Block>& blocks, int flight) {
  std::vector<StudyParameter> parameters;
  for (const Block& b : blocks) {
    if (b.flight >= 0 && b.flight != flight) continue;
    const FitParameter& p = spec.parameters[static_cast<std::size_t>(b.parameter)];
    parameters.push_back({p.path, p.paths});
  }
  return ParameterSpace(std::move(parameters));
}

/// The values of flight f's parameters at the current estimates (FlightSpace order).
std::vector<double> FlightValues(const std::vector<Block>& blocks, int flight) {
  std::vector<double> values;
  for (const Block& b : blocks) {
    if (b.flight < 0 || b.flight == flight) values.push_back(b.value());
  }
  return values;
}

/// Model-minus-measured of every observation of a flight at the current estimates (angles
/// wrapped); false when the simulation fails.
bool RawResiduals(const Evaluator& evaluator, const std::vector<Block>& blocks, int f,
                  const FlightObservations& obs, std::vector<double>* fitted,
                  std::vector<double>* residuals, std::string* error) {
  const PointRun<double> run = evaluator.Run<double>(FlightValues(blocks, f));
  if (!run.ok()) {
    *error = ObservationFailure(run.status, run.message);
    return false;
  }
  const std::vector<OutputRow<double>>& rows = run.rows;
  fitted->clear();
  residuals->clear();
  for (const Observation& o : obs.entries) {
    const double model = rows[static_cast<std::size_t>(o.time_index)][o.output_column];
    double d = model - o.measured;
    if (obs.groups[static_cast<std::size_t>(o.group)].angle) d -= 360.0 * std::round(d / 360.0);
    fitted->push_back(model);
    residuals->push_back(d);
  }
  return true;
}

/// Re-estimates the sigmas that are not given; returns the largest relative change, or a
/// negative number when a simulation failed.
double UpdateEstimatedSigmas(const std::vector<Evaluator>& evaluators, const std::vector<Block>& blocks,
                             std::vector<FlightObservations>* flights, long m, int n) {
  double change = 0.0;
  const double dof_fraction = 1.0 - static_cast<double>(n) / static_cast<double>(m);
  for (std::size_t f = 0; f < flights->size(); ++f) {
    FlightObservations& obs = (*flights)[f];
    std::vector<double> fitted, residuals;
    std::string error;
    if (!RawResiduals(evaluators[f], blocks, static_cast<int>(f), obs, &fitted, &residuals, &error)) return -1.0;
    for (std::size_t g = 0; g < obs.groups.size(); ++g) {
      ObservationGroup& group = obs.groups[g];
      if (!group.any_estimated) continue;
      double sum = 0.0;
      long count = 0;
      for (std::size_t k = 0; k < obs.entries.size(); ++k) {
        if (obs.entries[k].group != static_cast<int>(g) || obs.entries[k].sigma_given) continue;
        sum += residuals[k] * residuals[k];
        ++count;
      }
      double sigma = std::sqrt(sum / (static_cast<double>(count) * dof_fraction));
      if (!(sigma > 0.0)) sigma = std::numeric_limits<double>::min();  // an exact fit
      change = std::max(change, std::abs(sigma / group.estimated_sigma - 1.0));
      group.estimated_sigma = sigma;
      for (Observation& o : obs.entries) {
        if (o.group == static_cast<int>(g) && !o.sigma_given) o.sigma = sigma;
      }
    }
  }
  return change;
}

void FillResiduals(const FitSpec& spec, const std::vector<Evaluator>& evaluators,
                   const std::vector<Block>& blocks, const std::vector<FlightObservations>& flights,
                   FitSummary* summary) {
  double chi2 = 0.0;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    const FlightObservations& obs = flights[f];
    std::vector<double> fitted, residuals;
    std::string error;
    if (!RawResiduals(evaluators[f], blocks, static_cast<int>(f), obs, &fitted, &residuals, &error)) {
      summary->message += "; the simulation at the estimates failed for flight " +
                          spec.flights[f].name + ": " + error;
      continue;
    }
    std::vector<ObservableStatistics> stats(obs.groups.size());
    std::vector<double> sigma_sum2(obs.groups.size(), 0.0);
    std::vector<double> sigma_min(obs.groups.size(), HUGE_VAL), sigma_max(obs.groups.size(), 0.0);
    for (std::size_t g = 0; g < obs.groups.size(); ++g) {
      stats[g].flight = spec.flights[f].name;
      stats[g].column = obs.groups[g].column;
      stats[g].sigma_estimated = obs.groups[g].any_estimated;
    }
    for (std::size_t k = 0; k < obs.entries.size(); ++k) {
      const Observation& o = obs.entries[k];
      ObservableStatistics& s = stats[static_cast<std::size_t>(o.group)];
      const double r = residuals[k];
      const double z = r / o.sigma;
      ++s.count;
      s.rms += r * r;
      s.rms_normalized += z * z;
      s.max_abs = std::max(s.max_abs, std::abs(r));
      s.max_abs_normalized = std::max(s.max_abs_normalized, std::abs(z));
      const std::size_t g = static_cast<std::size_t>(o.group);
      sigma_sum2[g] += o.sigma * o.sigma;
      sigma_min[g] = std::min(sigma_min[g], o.sigma);
      sigma_max[g] = std::max(sigma_max[g], o.sigma);
      chi2 += z * z;
      summary->residuals.push_back({static_cast<int>(f), obs.groups[static_cast<std::size_t>(o.group)].column,
                                    obs.times_s[static_cast<std::size_t>(o.time_index)], o.measured,
                                    fitted[k], r, o.sigma, !o.sigma_given});
    }
    for (std::size_t g = 0; g < stats.size(); ++g) {
      ObservableStatistics& s = stats[g];
      if (s.count == 0) continue;
      const double count = static_cast<double>(s.count);
      s.rms = std::sqrt(s.rms / count);
      s.rms_normalized = std::sqrt(s.rms_normalized / count);
      s.sigma = sigma_min[g] == sigma_max[g] ? sigma_min[g] : std::sqrt(sigma_sum2[g] / count);
      summary->statistics.push_back(s);
    }
  }
  const long dof = summary->observations - summary->parameter_count;
  summary->reduced_chi_square = dof > 0 ? chi2 / static_cast<double>(dof) : std::numeric_limits<double>::quiet_NaN();
}

std::string SigmaNote(const std::vector<FlightObservations>& flights, const FitSpec& spec,
                      double reduced_chi_square, bool* estimated) {
  std::string groups;
  for (std::size_t f = 0; f < flights.size(); ++f) {
    for (const ObservationGroup& g : flights[f].groups) {
      if (!g.any_estimated) continue;
      groups += (groups.empty() ? "" : ", ") + spec.flights[f].name + "/" + g.column + " = " +
                FormatNumber(g.estimated_sigma);
    }
  }
  *estimated = !groups.empty();
  if (*estimated) {
    return "sigma not given for some observations; estimated from their residuals (" + groups +
           "), so the covariance of the estimates is scaled by the residual variance of those "
           "observations";
  }
  return "sigma given for every observation; the covariance is (J^T J)^-1 of the normalized "
         "residuals, not scaled by the residuals (reduced chi-square " +
         FormatNumber(reduced_chi_square) + ")";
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

}  // namespace

FitSummary Fit(const FitSpec& spec) {
  const auto start = std::chrono::steady_clock::now();
  if (spec.flights.empty() || spec.parameters.empty()) {
    throw std::invalid_argument("Fit: a fit needs at least one flight and one parameter");
  }
  const FitOptions& options = spec.options;
  FitSummary summary;
  const int n_flights = static_cast<int>(spec.flights.size());

  // Parameter blocks, in the order of the estimates: shared ones once, per-flight ones per flight.
  std::vector<Block> blocks;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    const FitParameter& param = spec.parameters[p];
    const int copies = param.per_flight ? n_flights : 1;
    for (int f = 0; f < copies; ++f) {
      const double initial = param.initial[param.initial.size() == 1 ? 0 : static_cast<std::size_t>(f)];
      blocks.push_back({static_cast<int>(p), param.per_flight ? f : -1, {initial, 1.0}, 0.0});
      ParameterEstimate e;
      e.path = param.path;
      e.paths = param.paths;
      e.flight = param.per_flight ? spec.flights[static_cast<std::size_t>(f)].name : "";
      e.name = EstimateName(param, e.flight);
      e.initial = initial;
      e.lower = param.lower;
      e.upper = param.upper;
      summary.parameters.push_back(e);
    }
  }
  std::vector<double*> block_pointers;
  for (Block& b : blocks) block_pointers.push_back(&b.x);

  std::vector<FlightObservations> observations;
  std::vector<Evaluator> evaluators;
  evaluators.reserve(spec.flights.size());  // the functors keep pointers to them
  for (std::size_t f = 0; f < spec.flights.size(); ++f) {
    const int flight = static_cast<int>(f);
    observations.push_back(MakeFlightObservations(spec.flights[f]));
    evaluators.push_back(MakeFlightEvaluator(spec.flights[f].problem, FlightSpace(spec, blocks, flight),
                                             observations.back().times_s));
    const PointRun<double> run = evaluators.back().Run<double>(FlightValues(blocks, flight));
    if (run.ok()) evaluators.back().set_max_steps(kStepBudgetFactor * run.steps + kStepBudgetMargin);
  }
  bool any_unknown_sigma = false;
  for (const FlightObservations& obs : observations) {
    summary.observations += static_cast<long>(obs.entries.size());
    for (const ObservationGroup& g : obs.groups) any_unknown_sigma |= g.any_estimated;
  }
  summary.parameter_count = static_cast<int>(blocks.size());

  EvaluationLog log(options.log);
  ceres::Problem problem;
  for (Block& b : blocks) problem.AddParameterBlock(&b.x, 1);
  for (int f = 0; f < n_flights; ++f) {
    std::vector<const ParameterMap*> maps;
    std::vector<double*> flight_blocks;
    for (Block& b : blocks) {
      if (b.flight >= 0 && b.flight != f) continue;
      maps.push_back(&b.map);
      flight_blocks.push_back(&b.x);
    }
    auto* functor = new FlightResidual(&spec.flights[static_cast<std::size_t>(f)],
                                       &evaluators[static_cast<std::size_t>(f)], maps,
                                       &observations[static_cast<std::size_t>(f)], options.loss,
                                       options.loss_scale, &log);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<FlightResidual, kJetSize>(functor);
    for (std::size_t i = 0; i < flight_blocks.size(); ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(functor->num_residuals());
    problem.AddResidualBlock(cost, nullptr, flight_blocks);
  }

  ScaleVariables(&problem, block_pointers, spec, summary.parameters, &blocks);

  ceres::Solver::Options solver_options = SolverOptions(options);
  int solve = 0;
  ProgressCallback progress(options.log, &solve);
  if (options.log) solver_options.callbacks.push_back(&progress);
  const int max_solves = any_unknown_sigma ? std::max(1, options.sigma_iterations) : 1;
  ceres::Solver::Summary ceres_summary;
  std::string sigma_status;
  for (solve = 1; solve <= max_solves; ++solve) {
    ceres::Solve(solver_options, &problem, &ceres_summary);
    if (solve == 1) summary.initial_cost = ceres_summary.initial_cost;
    summary.solves = solve;
    if (!any_unknown_sigma || ceres_summary.termination_type == ceres::FAILURE) break;
    const double change = UpdateEstimatedSigmas(evaluators, blocks, &observations, summary.observations,
                                                summary.parameter_count);
    if (change < 0.0) {
      sigma_status = "; the simulation failed while re-estimating sigma";
      break;
    }
    if (options.log) options.log("fit: re-estimated sigma (largest relative change " + FormatNumber(change) + ")");
    if (change < kSigmaSettled) break;
    if (solve == max_solves) {
      sigma_status = "; the estimated sigmas had not settled after " + std::to_string(max_solves) +
                     " solves (last relative change " + FormatNumber(change) + ")";
    }
  }
  summary.termination = ceres::TerminationTypeToString(ceres_summary.termination_type);
  summary.message = ceres_summary.message + sigma_status;
  summary.converged = ceres_summary.termination_type == ceres::CONVERGENCE;
  summary.iterations = std::max(0, static_cast<int>(ceres_summary.iterations.size()) - 1);
  summary.final_cost = ceres_summary.final_cost;

  for (std::size_t i = 0; i < blocks.size(); ++i) {
    ParameterEstimate& e = summary.parameters[i];
    e.estimate = blocks[i].value();
    const auto near = [&](double bound) {
      return std::abs(e.estimate - bound) <= 1e-9 * std::max(1.0, std::abs(bound));
    };
    e.at_bound = (e.lower && near(*e.lower)) || (e.upper && near(*e.upper));
  }
  if (ceres_summary.termination_type != ceres::FAILURE) {
    std::vector<double> scales, values;
    for (const Block& b : blocks) {
      scales.push_back(b.map.scale);
      values.push_back(b.value());
    }
    internal::ComputeUncertainty(&problem, block_pointers, scales, values, options.num_threads, &summary);
    FillResiduals(spec, evaluators, blocks, observations, &summary);
  } else {
    summary.covariance_message = "no covariance: the solver failed";
  }
  summary.sigma_note = SigmaNote(observations, spec, summary.reduced_chi_square, &summary.sigma_estimated);
  for (const ParameterEstimate& e : summary.parameters) {
    if (e.at_bound) summary.sigma_note += "; " + e.name + " is at a bound, its standard error is not meaningful";
  }

  for (int f = 0; f < n_flights; ++f) {
    summary.fitted_problems.push_back(evaluators[static_cast<std::size_t>(f)].SpecAt(FlightValues(blocks, f)));
  }
  summary.simulations = log.simulations();
  summary.failed_evaluations = log.failures();
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace sixdof
