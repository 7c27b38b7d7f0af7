#pragma once
// The result files of `sixdof fit`: fit.json, residuals.csv, and per flight the fitted problem
// (fitted.toml) and its trajectory (flown once more by study/run_problem.h).

#include <string>

#include "sixdof/core/output_set.h"
#include "sixdof/identification/fit.h"
#include "sixdof/identification/fit_spec.h"

namespace sixdof {

/// fit.json: program, fit file, solver and loss, Ceres termination, message, iterations, solves,
/// initial and final cost, observation and parameter counts, reduced chi-square, the sigma
/// note and estimated sigmas, `parameters` (a list of {name, path, flight, initial, estimate,
/// std_error, lower, upper, at_bound}; std_error null without a covariance), the covariance
/// status with any unidentifiable parameters, the correlation matrix (rows and columns in
/// `parameters` order), residual statistics per flight and observable, the flights, the
/// simulation count and the wall time (the only field that differs between identical runs).
std::string FormatFitJson(const FitSpec& spec, const FitSummary& summary);

/// residuals.csv, one row per observation: flight, column, time_s, measured, fitted, residual
/// (fitted - measured, angles wrapped to (-180, 180] deg), sigma, normalized (residual / sigma),
/// sigma_source ("given" or "estimated").
std::string FormatResidualsCsv(const FitSpec& spec, const FitSummary& summary);

/// fit.json and fit.resolved.toml (the fit file with every default, flights' problems inline);
/// unless the solver failed, residuals.csv and flights/<name>/{fitted.toml,
/// trajectory.csv} (the flight's own output sampling).
void AddFitFiles(const FitSpec& spec, const FitSummary& summary, OutputSet* out);

}  // namespace sixdof
