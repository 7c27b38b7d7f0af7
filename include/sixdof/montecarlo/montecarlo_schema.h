#pragma once
// The Monte Carlo file (montecarlo.toml) as a schema of the input machinery (input/schema.h):
// [montecarlo], [[dispersed]], [[correlated]], [[polar]], [[metrics]] (or one [metrics]),
// [point] and the inline base problem [base.*]. LoadMonteCarlo reads through it;
// problems/montecarlo/FORMAT.md's key tables are generated from it; FormatResolvedMonteCarlo
// writes it back.

#include <string>

#include "sixdof/input/read_context.h"
#include "sixdof/input/schema.h"
#include "sixdof/montecarlo/montecarlo_spec.h"

namespace sixdof {

/// The registry of the Monte Carlo file. Its [base] subtree keeps the table for the loader
/// (read with the problem schema, --set applied), as the optimization file's does.
const Schema& MonteCarloSchema();

/// montecarlo.resolved.toml: every key after defaults, --set and the command-line flags
/// (samples, seed), with the base problem inline as [base.*]: self-contained, and what the
/// MPI ranks other than 0 read. ParseMonteCarlo of the text gives the same spec.
std::string FormatResolvedMonteCarlo(const MonteCarloSpec& spec);

}  // namespace sixdof
