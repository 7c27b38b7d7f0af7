#pragma once
// The texts of `sixdof run`'s trajectory.csv and summary.json (written as one set by
// core/output_set.h).

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "sixdof/problem/problem_spec.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

struct ResonanceReport;  // analysis/resonance_report.h

/// One header line, one row per sample, shortest round-trip numbers: the columns of
/// OutputColumnNames() in their order, or only `columns` (OutputColumn indices) in the order
/// given (`sixdof run --columns`).
std::string FormatTrajectoryCsv(const Model<double>& model, const SimulationResult<double>& result,
                                std::span<const int> columns = {});
/// The same from the flight's rows, CalcOutputRows(model, result), computed once by a caller
/// that also writes summary.json.
std::string FormatTrajectoryCsv(const Model<double>& model, const std::vector<OutputRow<double>>& rows,
                                std::span<const int> columns = {});

/// Status, termination, final state, peak total angle of attack, the flight's figures
/// (simulation/flight_summary.h: flight_time_s, apogee {time_s, altitude_m, downrange_m},
/// impact = the terminal point {time_s, latitude_deg, longitude_deg, north_m, east_m,
/// downrange_m, crossrange_m, ground_range_m, speed_mps (Earth-relative),
/// flight_path_angle_deg}, max_mach and max_dynamic_pressure_pa {value, time_s}; all over the
/// output samples), integrator statistics, wall time (the only field that differs between
/// identical runs), program version; with `resonance`, its "resonance" object
/// (analysis/resonance_report.h) before "integrator".
std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result, double wall_time_s,
                              const ResonanceReport* resonance = nullptr);
/// The same with the flight's rows, CalcOutputRows(scenario.model, result), given.
std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result,
                              const std::vector<OutputRow<double>>& rows, double wall_time_s,
                              const ResonanceReport* resonance = nullptr);

}  // namespace sixdof
