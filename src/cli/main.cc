// The sixdof command: wires the subcommands, maps errors to exit codes (cli/exit_codes.h).

#include <algorithm>
#include <exception>
#include <iostream>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/deck_command.h"
#include "cli/exit_codes.h"
#include "cli/export_command.h"
#include "cli/fit_command.h"
#include "cli/measure_command.h"
#include "cli/montecarlo_command.h"
#include "cli/optimize_command.h"
#include "cli/plot_command.h"
#include "cli/run_command.h"
#include "sixdof/core/error.h"
#include "sixdof/core/interrupt.h"
#include "sixdof/core/provenance.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/core/output_set.h"

namespace {

/// Whether argv[position] names no subcommand of `app` (which has some): then the message, with
/// the nearest name, is printed.
bool UnknownSubcommand(const CLI::App& app, int argc, char** argv, int position, const std::string& who) {
  std::vector<std::string_view> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (names.empty() || argc <= position || argv[position][0] == '-' ||
      std::find(names.begin(), names.end(), std::string_view(argv[position])) != names.end()) {
    return false;
  }
  std::string known;
  for (std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
  std::cerr << who << ": unknown subcommand '" << argv[position] << "': expected one of " << known;
  if (const auto near = sixdof::NearestName(argv[position], names)) std::cerr << "; did you mean " << *near << "?";
  std::cerr << "\n(" << who << " --help lists them)\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sixdof::cli;
  sixdof::InstallInterruptHandlers();  // first: a signal during start-up is a stop request too
  sixdof::SetCommandLine(argc, argv);  // the results' provenance
  CLI::App app{"sixdof: six-degree-of-freedom trajectories of unpowered rigid bodies near a "
               "rotating Earth (after NOLTR 64-225), with design optimization, aerodynamic "
               "identification and dispersion analysis."};
  app.set_version_flag("--version", std::string("sixdof ") + SIXDOF_VERSION + " (git " + sixdof::GitDescription() + ")");
  app.require_subcommand(1);

  RunCommandOptions run_options;
  SetUpRunCommand(app, run_options);
  DeckOptions deck_options;
  SetUpDeckCommand(app, deck_options);
  OptimizeOptions optimize_options;
  SetUpOptimizeCommand(app, optimize_options);
  PlotOptions plot_options;
  SetUpPlotCommand(app, plot_options);
  FitCommandOptions fit_options;
  SetUpFitCommand(app, fit_options);
  MeasureOptions measure_options;
  SetUpMeasureCommand(app, measure_options);
  MonteCarloOptions montecarlo_options;
  SetUpMonteCarloCommand(app, montecarlo_options);
  ExportOptions export_options;
  SetUpExportCommand(app, export_options);

  // An unknown subcommand is named, with the nearest one (CLI11 would say "A subcommand is
  // required" for `sixdof simulate` or `sixdof export kmz`).
  if (UnknownSubcommand(app, argc, argv, 1, "sixdof")) return kExitInputError;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (argc >= 2 && sub->get_name() == argv[1] &&
        UnknownSubcommand(*sub, argc, argv, 2, std::string("sixdof ") + argv[1])) {
      return kExitInputError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitInputError;
  }
  try {
    if (app.got_subcommand("run")) return RunRunCommand(run_options);
    if (app.got_subcommand("deck")) return RunDeckCommand(deck_options);
    if (app.got_subcommand("optimize")) return RunOptimizeCommand(optimize_options);
    if (app.got_subcommand("plot")) return RunPlotCommand(plot_options);
    if (app.got_subcommand("fit")) return RunFitCommand(fit_options);
    if (app.got_subcommand("measure")) return RunMeasureCommand(measure_options);
    if (app.got_subcommand("montecarlo")) return RunMonteCarloCommand(montecarlo_options);
    if (app.got_subcommand("export")) return RunExportCommand(export_options);
  } catch (const sixdof::InputError& e) {
    std::cerr << "sixdof: input error:\n" << e.what() << "\n";
    return kExitInputError;
  } catch (const sixdof::OutputFolderError& e) {
    std::cerr << "sixdof: output folder: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "sixdof: error: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitFailure;
}
