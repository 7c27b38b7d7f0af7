#pragma once
// The files of `sixdof deck`: per run a folder run_<n>/ with trajectory.csv and summary.json of
// the printed steps, listing.txt (legacy_listing.h) and problem.resolved.toml; or, for
// --to-toml, the equivalent problem files run_<n>.toml.

#include <string>

#include "sixdof/core/output_set.h"
#include "sixdof/legacy/legacy_deck.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

/// The folder of a run: "run_<n>".
std::string DeckRunFolder(const DeckRun& run);

/// run_<n>/{trajectory.csv,listing.txt,summary.json,problem.resolved.toml} of one simulated
/// run (its scenario sampled every DeckSampleStride(run) steps).
void AddDeckRunFiles(const LegacyDeck& deck, const DeckRun& run, const Scenario<double>& scenario,
                     const SimulationResult<double>& result, double wall_time_s, OutputSet* out);

/// run_<n>.toml for every run.
void AddDeckTomlFiles(const LegacyDeck& deck, OutputSet* out);

}  // namespace sixdof
