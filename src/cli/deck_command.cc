#include "cli/deck_command.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <vector>

#include "cli/exit_codes.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/legacy/legacy_deck.h"
#include "sixdof/legacy/legacy_listing.h"
#include "sixdof/problem/write_problem.h"
#include "sixdof/problem/write_results.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof::cli {

void SetUpDeckCommand(CLI::App& app, DeckOptions& options) {
  CLI::App* deck = app.add_subcommand(
      "deck", "Run a card deck of the 1964 program (NOLTR 64-225 \"Input\"): per run a folder "
              "run_<n>/ with trajectory.csv, listing.txt (the printout of Table 12), "
              "summary.json and problem.resolved.toml; or, with --to-toml, the equivalent "
              "problem files run_<n>.toml.");
  deck->add_option("deck", options.deck_file, "Card deck (text, one card per line)")->required();
  deck->add_option("--out", options.out_dir, "Output folder (default: results/<deck file stem>/)");
  deck->add_option("--tape", options.tape_file,
                   "The special tape for an ITAB = 1 deck without its own TAPER job: a TAPER job "
                   "(MEMTAB tables, a blank card, the termination card)");
  deck->add_flag("--to-toml", options.to_toml,
                 "Write the equivalent problem files instead of running");
  deck->add_flag("--quiet", options.quiet, "Print nothing but errors");
}

int RunDeckCommand(const DeckOptions& options) {
  const LegacyDeck deck = LoadLegacyDeck(options.deck_file, options.tape_file);
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("results") / std::filesystem::path(options.deck_file).stem()
          : std::filesystem::path(options.out_dir);

  if (options.to_toml) {
    std::filesystem::create_directories(out);
    for (const DeckRun& run : deck.runs) {
      const std::string name = "run_" + std::to_string(run.index) + ".toml";
      WriteFileAtomically(out, name, FormatResolvedProblem(run.spec));
      if (!options.quiet) std::cout << "sixdof deck: wrote " << (out / name).string() << "\n";
    }
    return kExitOk;
  }

  // Every scenario is built before anything is written.
  std::vector<Scenario<double>> scenarios;
  for (const DeckRun& run : deck.runs) {
    scenarios.push_back(BuildScenario<double>(run.spec));
    scenarios.back().output.every_steps = DeckSampleStride(run);  // listing.txt's steps
  }
  int exit_code = kExitOk;
  for (std::size_t i = 0; i < deck.runs.size(); ++i) {
    const DeckRun& run = deck.runs[i];
    const Scenario<double>& scenario = scenarios[i];
    const auto start = std::chrono::steady_clock::now();
    const SimulationResult<double> result = Simulate(scenario);
    const double wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const SimulationResult<double> printed =
        DeckPrintedSamples(run, result, DeckSampleStride(run));
    const std::filesystem::path dir = out / ("run_" + std::to_string(run.index));
    std::filesystem::create_directories(dir);
    WriteFileAtomically(dir, "trajectory.csv", FormatTrajectoryCsv(scenario.model, printed));
    WriteFileAtomically(dir, "listing.txt", FormatDeckListing(deck, run, scenario.model, result));
    WriteFileAtomically(dir, "summary.json",
                        FormatSummaryJson(run.spec, scenario, printed, wall_time_s));
    WriteFileAtomically(dir, "problem.resolved.toml", FormatResolvedProblem(run.spec));
    if (!options.quiet) {
      std::cout << "sixdof deck: run " << run.index << " (KY(2) = " << run.ky[2]
                << "): " << ToString(result.status) << " (" << ToString(result.reason)
                << ") at t = " << result.final_sample().time_s << " s after "
                << result.stats.steps << " steps; wrote " << dir.string()
                << "/{trajectory.csv,listing.txt,summary.json,problem.resolved.toml}\n";
    }
    if (!result.ok()) {
      std::cerr << "sixdof deck: run " << run.index << " stopped: " << ToString(result.status)
                << ": " << result.message << "\n";
      exit_code = kExitNumericalFailure;
    }
  }
  return exit_code;
}

}  // namespace sixdof::cli
