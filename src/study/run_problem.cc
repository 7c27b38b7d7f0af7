#include "sixdof/study/run_problem.h"

#include <chrono>

#include "sixdof/analysis/resonance_series.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/write_problem.h"
#include "sixdof/problem/write_results.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof {

Scenario<double> PrepareRun(const ProblemSpec& spec, const RunOptions& options) {
  Scenario<double> scenario = BuildScenario<double>(spec);
  if (options.every_steps >= 0) scenario.output.every_steps = options.every_steps;
  scenario.integrator.stop_on_interrupt = options.stop_on_interrupt;
  return scenario;
}

RunResult RunScenario(Scenario<double> scenario, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RunResult run;
  run.scenario = std::move(scenario);
  run.result = Simulate(run.scenario);
  if (options.resonance) run.resonance = AnalyzeResonance(run.scenario.model, run.result);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

RunResult RunProblem(const ProblemSpec& spec, const RunOptions& options) {
  return RunScenario(PrepareRun(spec, options), options);
}

void AddRunFiles(const ProblemSpec& spec, const RunResult& run, OutputSet* out,
                 std::span<const int> columns) {
  const std::vector<OutputRow<double>> rows = CalcOutputRows(run.scenario.model, run.result);
  out->Add("trajectory.csv", FormatTrajectoryCsv(run.scenario.model, rows, columns));
  if (run.resonance) out->Add("resonance.csv", FormatResonanceCsv(run.resonance->rows));
  out->Add("summary.json", FormatSummaryJson(spec, run.scenario, run.result, rows, run.wall_time_s,
                                             run.resonance ? &*run.resonance : nullptr));
  out->Add("problem.resolved.toml", FormatResolvedProblem(spec));
}

}  // namespace sixdof
