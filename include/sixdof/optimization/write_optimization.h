#pragma once
// The result files of `sixdof optimize`: the initial and the optimal design flown once more in
// double (study/run_problem.h), then optimization.json, optimization.csv,
// optimization.resolved.toml (the file with every default, base problem inline), optimum.toml, the
// optimal trajectory.csv and summary.json, trajectory_initial.csv
// (optimization_output.h formats them; the CLI draws plots/ from them with gnuplot).

#include <vector>

#include "sixdof/core/output_set.h"
#include "sixdof/optimization/optimization_output.h"
#include "sixdof/optimization/robust_validation.h"

namespace sixdof {

/// The before/after numbers the files report (for the command's printout).
struct OptimizationReport {
  FlightReport before;
  FlightReport after;
  std::vector<double> exact_before;  ///< ExactMetrics of the initial design
  std::vector<double> exact_after;   ///< ... of the optimum
};

/// With a validation (robust design), also validation.csv and
/// optimization.json's "validation"; with [dispersion], dispersion.resolved.toml (the resolved
/// optimization names it).
OptimizationReport AddOptimizationFiles(const DesignProblem& problem, const OptimizationResult& result,
                                        OutputSet* out, const RobustValidation* validation = nullptr);

}  // namespace sixdof
