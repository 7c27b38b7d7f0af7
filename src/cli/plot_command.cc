#include "cli/plot_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/exit_codes.h"
#include "cli/validators.h"
#include "cli/gnuplot_runner.h"
#include "cli/plot_fit.h"
#include "cli/plot_montecarlo.h"
#include "cli/plot_optimization.h"
#include "cli/plot_scripts.h"
#include "cli/result_text.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;


std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(InputIssue{path.string(), "", 0, "", "a readable file"});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The fewest output samples per cycle of the rosette's fastest rotation (either mode's
/// frequency, or the spin that turns the trim arm) along the flight, with its row; +inf when
/// no two rows give one. Below ~16 the rosette's loops alias into polygons.
std::pair<double, const ResonanceRow*> FewestSamplesPerCycle(const std::vector<ResonanceRow>& rows) {
  std::pair<double, const ResonanceRow*> fewest{INFINITY, nullptr};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double dt = rows[i][kResTime] - rows[i - 1][kResTime];
    double w = 0.0;
    for (ResonanceColumn c : {kResFastFrequency, kResSlowFrequency, kResSpin})
      if (std::isfinite(rows[i][c])) w = std::max(w, std::abs(rows[i][c]));
    if (dt > 0.0 && w > 0.0 && 2.0 * M_PI / (w * dt) < fewest.first) fewest = {2.0 * M_PI / (w * dt), &rows[i]};
  }
  return fewest;
}

}  // namespace

void SetUpPlotCommand(CLI::App& app, PlotOptions& options) {
  CLI::App* plot = app.add_subcommand(
      "plot", "Draw a result folder of `sixdof run` with gnuplot (PNG and SVG): total angle of "
              "attack with the resonance crossings, the resonance diagram, the alpha-beta rosette, "
              "altitude against downrange, Mach number and airspeed, spin rate. Also the folders "
              "of `sixdof optimize` (initial design against optimum, convergence, validation), "
              "of `sixdof fit` (measured against fitted, residuals) and of "
              "`sixdof montecarlo` (impact dispersion with its ellipses, and per metric the "
              "histogram, running mean and most influential input).");
  plot->add_option("result_dir", options.result_dir,
                   "Result folder holding trajectory.csv (and resonance.csv from run --resonance), "
                   "or written by sixdof fit or sixdof montecarlo")
      ->required();
  plot->add_option("--out", options.out_dir, "Folder for the figures (default: RESULT_DIR/plots)")
      ->check(NonEmpty());
  plot->add_option("--gnuplot", options.gnuplot, "gnuplot program to run (default: gnuplot)");
  plot->add_flag("--quiet", options.quiet, "Print nothing but errors");
}

int RunPlotCommand(const PlotOptions& options) {
  const fs::path dir(options.result_dir);
  if (!fs::is_directory(dir))
    throw InputError(InputIssue{dir.string(), "", 0, "",
                                "a result folder written by sixdof run (no such folder)"});
  if (IsFitResultDir(dir)) return RunFitPlots(dir, options.out_dir, options.gnuplot, options.quiet);
  if (IsMonteCarloResultDir(dir))
    return RunMonteCarloPlots(dir, options.out_dir, options.gnuplot, options.quiet);
  if (IsOptimizationResultDir(dir))
    return RunOptimizationPlots(dir, options.out_dir, options.gnuplot, options.quiet);
  PlotInput input;
  input.title = ResultName(dir, "summary.json", "problem");
  input.trajectory = fs::absolute(dir / "trajectory.csv");
  if (!fs::is_regular_file(input.trajectory))
    throw InputError(InputIssue{input.trajectory.string(), "", 0, "",
                                "trajectory.csv in the result folder (written by sixdof run); "
                                "the file does not exist"});
  input.columns = ReadTrajectoryColumns(input.trajectory);
  const fs::path resonance = fs::absolute(dir / "resonance.csv");
  if (fs::is_regular_file(resonance)) {
    input.resonance = resonance;
    input.rows = ParseResonanceCsv(ReadText(resonance), resonance.string());
    input.events = FindResonanceEvents(input.rows, input.band);
  }

  const fs::path out = options.out_dir.empty() ? fs::absolute(dir / "plots") : fs::absolute(options.out_dir);
  const int code = RunGnuplotScripts(options.gnuplot, out, MakePlotScripts(input, out), options.quiet);
  if (code != kExitOk) return code;
  if (!options.quiet) {
    const auto [fewest, row] = FewestSamplesPerCycle(input.rows);
    if (row != nullptr && fewest < 16.0)
      std::cout << "sixdof plot: the rosette has " << FormatNumber(std::round(fewest * 10) / 10)
                << " samples per cycle of its fastest rotation at t = " << FormatNumber((*row)[kResTime])
                << " s (it draws polygons below ~16): set output.every_s smaller for a smooth rosette\n";
    if (!input.resonance)
      std::cout << "sixdof plot: no resonance.csv in " << dir.string()
                << ": no resonance marks or diagram (run with --resonance, or set [analysis] "
                   "resonance = true)\n";
  }
  return kExitOk;
}

}  // namespace sixdof::cli
