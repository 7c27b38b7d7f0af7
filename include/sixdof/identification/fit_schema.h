#pragma once
// The fit file (fit.toml) as a schema of the input machinery (input/schema.h): [fit],
// [sigma], [[flight]] (each with its own sigma table, --set entries and optionally an inline
// base problem [flight.base.*]) and [[parameter]]. LoadFitFile (identification/fit_spec.h)
// reads through it; the key tables of problems/fit/README.md are generated from it
// (input/format_page.h); FormatResolvedFit writes it back.

#include <string>
#include <vector>

#include "sixdof/identification/fit_spec.h"
#include "sixdof/input/schema.h"

namespace sixdof {

/// The registry of the fit file. Its object is the reader's view of the file (private to
/// the reader), not FitSpec: FormatResolvedFit is the way to write a FitSpec.
const Schema& FitSchema();

/// fit.resolved.toml: the fit as it runs, every key with its value after defaults ([fit]
/// options, each flight's name and its sigma table with [sigma] merged in, each parameter's
/// initial values), each flight's problem inline as [flight.base.*] (--set entries applied;
/// tables inline) and its measurement file by absolute path. ParseFitFile of the text gives
/// the same spec: the same options, parameters, flights, sigma tables, problems (DifferingPaths
/// with ProblemSchema()) and measurements; problem_file and measurements_file name where
/// things were read.
std::string FormatResolvedFit(const FitSpec& spec);

/// Display paths of what differs between two fit specs as far as a fit file can tell (each
/// measurement file compared by its absolute path, not its content); empty: the same.
std::vector<std::string> DifferingFitPaths(const FitSpec& a, const FitSpec& b);

}  // namespace sixdof
