#include "cli/deck_command.h"

#include <filesystem>
#include <iostream>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/progress.h"
#include "cli/validators.h"
#include "sixdof/legacy/deck_outputs.h"
#include "sixdof/legacy/legacy_deck.h"
#include "sixdof/legacy/legacy_listing.h"
#include "sixdof/study/run_problem.h"

namespace sixdof::cli {

void SetUpDeckCommand(CLI::App& app, DeckOptions& options) {
  CLI::App* deck = app.add_subcommand(
      "deck", "Run a card deck of the 1964 program (NOLTR 64-225 \"Input\"): per run a folder "
              "run_<n>/ with trajectory.csv, listing.txt (the printout of Table 12), "
              "summary.json and problem.resolved.toml; or, with --to-toml, the equivalent "
              "problem files run_<n>.toml.");
  deck->add_option("deck", options.deck_file, "Card deck (text, one card per line)")->required();
  deck->add_option("--out", options.out_dir, "Output folder (default: results/<deck file stem>/)")
      ->check(NonEmpty());
  deck->add_option("--tape", options.tape_file,
                   "The special tape for an ITAB = 1 deck without its own TAPER job: a TAPER job "
                   "(MEMTAB tables, a blank card, the termination card)");
  deck->add_flag("--to-toml", options.to_toml,
                 "Write the equivalent problem files instead of running");
  AddVerbosityFlags(deck, options.quiet, options.verbose);
  AddInputPolicyFlags(deck, options.input);
}

int RunDeckCommand(const DeckOptions& options) {
  ApplyInputPolicy(options.input);
  const LegacyDeck deck = LoadLegacyDeck(options.deck_file, options.tape_file);
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("results") / std::filesystem::path(options.deck_file).stem()
          : std::filesystem::path(options.out_dir);
  OutputSet files(out);
  if (options.to_toml) {
    AddDeckTomlFiles(deck, &files);
    for (const std::filesystem::path& path : files.Commit()) {
      if (!options.quiet) std::cout << "sixdof deck: wrote " << path.string() << "\n";
    }
    return kExitOk;
  }
  // Every scenario is built before anything is simulated or written.
  std::vector<Scenario<double>> scenarios;
  for (const DeckRun& run : deck.runs) {
    sixdof::RunOptions run_options;
    run_options.every_steps = DeckSampleStride(run);  // listing.txt's steps
    run_options.stop_on_interrupt = true;
    scenarios.push_back(PrepareRun(run.spec, run_options));
  }
  files.Lock();
  std::vector<RunResult> results;
  ProgressLine progress("deck", deck.runs.size(), VerbosityOf(options.quiet || deck.runs.size() < 2, options.verbose), "runs");
  for (std::size_t i = 0; i < deck.runs.size(); ++i) {
    if (InterruptRequested()) {
      std::cerr << "sixdof deck: interrupted (signal " << InterruptSignal() << "); nothing written\n";
      return ExitInterrupted();
    }
    results.push_back(RunScenario(std::move(scenarios[i])));
    const RunResult& r = results.back();
    AddDeckRunFiles(deck, deck.runs[i], r.scenario, r.result, r.wall_time_s, &files);
    progress.Tick(!r.result.ok());
  }
  progress.Finish();
  if (InterruptRequested()) {
    std::cerr << "sixdof deck: interrupted (signal " << InterruptSignal() << "); nothing written\n";
    return ExitInterrupted();
  }
  files.Commit();
  int exit_code = kExitOk;
  for (std::size_t i = 0; i < deck.runs.size(); ++i) {
    const DeckRun& run = deck.runs[i];
    const SimulationResult<double>& result = results[i].result;
    if (!options.quiet) {
      std::cout << "sixdof deck: run " << run.index << " (KY(2) = " << run.ky[2]
                << "): " << ToString(result.status) << " (" << ToString(result.reason)
                << ") at t = " << result.final_sample().time_s << " s after "
                << result.stats.steps << " steps; wrote " << (out / DeckRunFolder(run)).string()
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
