// The sixdof command: wires the subcommands, maps errors to exit codes (cli/exit_codes.h).

#include <algorithm>
#include <exception>
#include <functional>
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

struct Subcommand {
  std::string_view name;
  std::function<void()> set_up;  ///< adds the subcommand and its options to the app
  std::function<int()> run;      ///< after parsing: the exit code
};

struct CommandOptions {
  sixdof::cli::RunCommandOptions run;
  sixdof::cli::DeckOptions deck;
  sixdof::cli::OptimizeOptions optimize;
  sixdof::cli::PlotOptions plot;
  sixdof::cli::FitCommandOptions fit;
  sixdof::cli::MeasureOptions measure;
  sixdof::cli::MonteCarloOptions montecarlo;
  sixdof::cli::ExportOptions export_;
};

/// The subcommands in the order of `sixdof --help`.
std::vector<Subcommand> Subcommands(CLI::App& app, CommandOptions& o) {
  using namespace sixdof::cli;
  return {
      {"run", [&] { SetUpRunCommand(app, o.run); }, [&] { return RunRunCommand(o.run); }},
      {"deck", [&] { SetUpDeckCommand(app, o.deck); }, [&] { return RunDeckCommand(o.deck); }},
      {"optimize", [&] { SetUpOptimizeCommand(app, o.optimize); },
       [&] { return RunOptimizeCommand(o.optimize); }},
      {"plot", [&] { SetUpPlotCommand(app, o.plot); }, [&] { return RunPlotCommand(o.plot); }},
      {"fit", [&] { SetUpFitCommand(app, o.fit); }, [&] { return RunFitCommand(o.fit); }},
      {"measure", [&] { SetUpMeasureCommand(app, o.measure); },
       [&] { return RunMeasureCommand(o.measure); }},
      {"montecarlo", [&] { SetUpMonteCarloCommand(app, o.montecarlo); },
       [&] { return RunMonteCarloCommand(o.montecarlo); }},
      {"export", [&] { SetUpExportCommand(app, o.export_); },
       [&] { return RunExportCommand(o.export_); }},
  };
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

  CommandOptions options;
  const std::vector<Subcommand> subcommands = Subcommands(app, options);
  // Only the subcommand named in argv[1] is set up when it is one (its options are most of
  // the start-up's own work), none for --version, all of them for anything else (--help, a
  // misspelling).
  const std::string_view named = argc >= 2 ? argv[1] : "";
  const bool known = std::any_of(subcommands.begin(), subcommands.end(),
                                 [&](const Subcommand& s) { return s.name == named; });
  for (const Subcommand& s : subcommands) {
    if (named != "--version" && (!known || s.name == named)) s.set_up();
  }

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
    for (const CLI::App* sub : app.get_subcommands()) {  // the one parsed
      for (const Subcommand& s : subcommands) {
        if (s.name == sub->get_name()) return s.run();
      }
    }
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
