#pragma once
// The texts of `sixdof run`'s trajectory.csv and summary.json (written as one set by
// core/output_set.h).

#include <filesystem>
#include <string>

#include "sixdof/problem/problem_spec.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

struct ResonanceReport;  // analysis/resonance_report.h

/// One header line of OutputColumnNames(), one row per sample, shortest round-trip numbers.
std::string FormatTrajectoryCsv(const Model<double>& model, const SimulationResult<double>& result);

/// Status, termination, final state, peak total angle of attack, integrator statistics,
/// wall time (the only field that differs between identical runs), program version; with
/// `resonance`, its "resonance" object (analysis/resonance_report.h) before "integrator".
std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result, double wall_time_s,
                              const ResonanceReport* resonance = nullptr);

}  // namespace sixdof
