#pragma once
// Reading montecarlo.toml (format: problems/montecarlo/FORMAT.md) into a MonteCarloSpec.
// Every issue is collected and thrown once as an InputError naming the file, line, key path
// (e.g. "dispersed[2].sigma"), the value as written and what was expected.

#include <filesystem>
#include <string>
#include <vector>

#include "sixdof/montecarlo/montecarlo_spec.h"

namespace sixdof {

/// Reads the Monte Carlo file and its base problem (`[montecarlo] problem = "file"`, relative
/// to this file, or an inline [base]); `base_overrides` are --set entries applied to the base
/// problem, which is validated. Checks every path against the base problem (its value is each
/// input's nominal), every distribution's parameters, that a correlated group's matrix is
/// positive definite, and that no problem path is dispersed twice.
MonteCarloSpec LoadMonteCarlo(const std::filesystem::path& file,
                              const std::vector<std::string>& base_overrides = {});

/// Same, from text; `source_name` is the file name for messages and relative paths.
MonteCarloSpec ParseMonteCarlo(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& base_overrides = {});

/// The dispersed inputs of a Monte Carlo file for another study's base problem (the robust
/// design's [dispersion]): the file read as LoadMonteCarlo reads it, but its [[dispersed]],
/// [[correlated]] and [[polar]] tables are checked against `base` (whose values are the
/// nominals), which becomes the spec's base; the file's own base problem is not read.
MonteCarloSpec LoadDispersedInputs(const std::filesystem::path& file, const ProblemSpec& base);

}  // namespace sixdof
