#include "sixdof/optimization/write_optimization.h"

#include "sixdof/montecarlo/montecarlo_schema.h"
#include "sixdof/optimization/optimization_schema.h"
#include "sixdof/problem/write_problem.h"
#include "sixdof/problem/write_results.h"
#include "sixdof/study/run_problem.h"

namespace sixdof {

OptimizationReport AddOptimizationFiles(const DesignProblem& problem, const OptimizationResult& result,
                                        OutputSet* out, const RobustValidation* validation) {
  const OptimizationSpec& spec = problem.spec();
  const ProblemSpec optimal_spec = problem.SpecAt(result.x);
  const RunResult initial = RunProblem(problem.SpecAt(problem.InitialPoint()));
  const RunResult optimal = RunProblem(optimal_spec);
  OptimizationReport report;
  report.before = MakeFlightReport(initial.scenario.model, initial.result);
  report.after = MakeFlightReport(optimal.scenario.model, optimal.result);
  report.exact_before = ExactMetrics(problem, initial.scenario.model, initial.result);
  report.exact_after = ExactMetrics(problem, optimal.scenario.model, optimal.result);

  if (spec.dispersion.enabled()) {  // self-contained: the dispersion file beside it
    OptimizationSpec resolved = spec;
    resolved.dispersion.montecarlo = "dispersion.resolved.toml";
    out->Add("optimization.resolved.toml", FormatResolvedOptimization(resolved));
    out->Add("dispersion.resolved.toml", FormatResolvedMonteCarlo(spec.dispersion.inputs));
  } else {
    out->Add("optimization.resolved.toml", FormatResolvedOptimization(spec));
  }
  if (validation != nullptr) {
    out->Add("validation.csv", FormatValidationCsv(*validation));
  }
  out->Add("optimization.csv", FormatOptimizationCsv(problem, result));
  out->Add("optimum.toml", FormatResolvedProblem(optimal_spec));
  out->Add("trajectory.csv", FormatTrajectoryCsv(optimal.scenario.model, optimal.result));
  out->Add("summary.json",
           FormatSummaryJson(optimal_spec, optimal.scenario, optimal.result, optimal.wall_time_s));
  out->Add("trajectory_initial.csv", FormatTrajectoryCsv(initial.scenario.model, initial.result));
  out->Add("optimization.json", FormatOptimizationJson(problem, result, report.before, report.after,
                                                       report.exact_before, report.exact_after, validation));
  return report;
}

}  // namespace sixdof
