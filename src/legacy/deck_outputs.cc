#include "sixdof/legacy/deck_outputs.h"

#include "sixdof/legacy/legacy_listing.h"
#include "sixdof/problem/write_problem.h"
#include "sixdof/problem/write_results.h"

namespace sixdof {

std::string DeckRunFolder(const DeckRun& run) { return "run_" + std::to_string(run.index); }

void AddDeckRunFiles(const LegacyDeck& deck, const DeckRun& run, const Scenario<double>& scenario,
                     const SimulationResult<double>& result, double wall_time_s, OutputSet* out) {
  const SimulationResult<double> printed = DeckPrintedSamples(run, result, DeckSampleStride(run));
  const std::string dir = DeckRunFolder(run) + "/";
  out->Add(dir + "trajectory.csv", FormatTrajectoryCsv(scenario.model, printed));
  out->Add(dir + "listing.txt", FormatDeckListing(deck, run, scenario.model, result));
  out->Add(dir + "summary.json", FormatSummaryJson(run.spec, scenario, printed, wall_time_s));
  out->Add(dir + "problem.resolved.toml", FormatResolvedProblem(run.spec));
}

void AddDeckTomlFiles(const LegacyDeck& deck, OutputSet* out) {
  for (const DeckRun& run : deck.runs) {
    out->Add(DeckRunFolder(run) + ".toml", FormatResolvedProblem(run.spec));
  }
}

}  // namespace sixdof
