#pragma once
// The single-flight study: one problem, built and simulated once, with the optional resonance
// analysis (analysis/resonance_report.h), and the files of `sixdof run`. `run`, `deck`,
// `optimize` (the initial and optimal designs) and `fit` (the fitted flights) all fly their
// reported trajectories through here.

#include <optional>
#include <span>

#include "sixdof/analysis/resonance_report.h"
#include "sixdof/core/output_set.h"
#include "sixdof/problem/problem_spec.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

struct RunOptions {
  bool resonance = false;  ///< also the resonance analysis (as [analysis] resonance = true)
  int every_steps = -1;    ///< >= 0: replaces output.every_steps (the deck's listing stride)
  bool stop_on_interrupt = false;  ///< SIGINT/SIGTERM end the simulation (IntegratorOptions)
};

struct RunResult {
  Scenario<double> scenario;
  SimulationResult<double> result;
  std::optional<ResonanceReport> resonance;
  double wall_time_s = 0.0;  ///< of the simulation (and analysis)
};

/// The scenario of a validated problem; InputError when it cannot be built.
Scenario<double> PrepareRun(const ProblemSpec& spec, const RunOptions& options = {});

/// Simulates a prepared scenario (and analyses it when asked).
RunResult RunScenario(Scenario<double> scenario, const RunOptions& options = {});

/// PrepareRun + RunScenario.
RunResult RunProblem(const ProblemSpec& spec, const RunOptions& options = {});

/// The files of `sixdof run`: trajectory.csv (every column, or only `columns`: OutputColumn
/// indices in their order, problem/write_results.h), resonance.csv (with the analysis),
/// summary.json and problem.resolved.toml.
void AddRunFiles(const ProblemSpec& spec, const RunResult& run, OutputSet* out,
                 std::span<const int> columns = {});

}  // namespace sixdof
