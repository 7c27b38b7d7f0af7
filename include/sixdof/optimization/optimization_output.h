#pragma once
// The files of `sixdof optimize` besides trajectory.csv and summary.json (problem/
// write_results.h): optimization.csv (one row per iteration), optimization.json (solver,
// status, optimum, before/after flight numbers) and the SVG plots.

#include <optional>
#include <string>
#include <vector>

#include "sixdof/optimization/optimize.h"
#include "sixdof/optimization/robust_validation.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

/// Resonance numbers of one flight, for the before/after comparison (exact peaks of the
/// sampled trajectory, no smoothing).
struct FlightReport {
  bool ok = false;
  std::string status;                       ///< the simulation's status
  double flight_time_s = 0.0;
  double peak_total_aoa_deg = 0.0;
  double peak_time_s = 0.0;
  std::optional<double> peak_amplification;  ///< peak alpha_bar / local trim (with a trim)
  std::optional<double> amplification_time_s;
  std::optional<double> trim_angle_deg;      ///< at the time of the peak amplification
  double final_spin_radps = 0.0;
  double range_m = 0.0;
  std::vector<double> time_s;         ///< for plots
  std::vector<double> total_aoa_deg;  ///< for plots
};

FlightReport MakeFlightReport(const Model<double>& model, const SimulationResult<double>& result);

/// The objective terms' and constraints' metrics of one flight without smoothing (the exact
/// maxima of the sampled trajectory), in DesignProblem order; NaN if the flight failed.
std::vector<double> ExactMetrics(const DesignProblem& problem, const Model<double>& model,
                                 const SimulationResult<double>& result);

/// Header: start, iteration, objective, one column per constraint (its metric name),
/// max_violation, one per variable (its path), gradient_norm, simulations.
std::string FormatOptimizationCsv(const DesignProblem& problem, const OptimizationResult& result);

/// solver, algorithm, status, message, iterations, simulations, wall_time_s, variables (list
/// of {path, value, initial, lower, upper, scale}), objective (value, terms), constraints
/// (metric, value, bounds, satisfied), starts, failed evaluations, and `initial_flight` /
/// `optimal_flight` (FlightReport numbers).
/// `exact_initial` / `exact_optimum` (ExactMetrics) are written as each term's and
/// constraint's exact_initial_value / exact_value.
std::string FormatOptimizationJson(const DesignProblem& problem, const OptimizationResult& result,
                                   const FlightReport& initial, const FlightReport& optimum,
                                   const std::vector<double>& exact_initial,
                                   const std::vector<double>& exact_optimum,
                                   const RobustValidation* validation = nullptr);

}  // namespace sixdof
