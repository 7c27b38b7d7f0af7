#include "cli/plot_command.h"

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
#include "cli/plot_scripts.h"
#include "cli/result_text.h"
#include "sixdof/core/error.h"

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

/// The 1-based columns of trajectory.csv that the plots use, from its header line.
TrajectoryColumns ReadTrajectoryColumns(const fs::path& path) {
  const std::vector<std::string> names =
      ReadCsvHeader(path, "a trajectory.csv written by sixdof run (empty or unreadable)");
  TrajectoryColumns columns;
  std::vector<InputIssue> issues;
  const auto find = [&](const char* name, int* column) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) *column = static_cast<int>(i) + 1;
    if (*column == 0)
      issues.push_back({path.string(), name, 1, "",
                        "a column of that name in the header (trajectory.csv of sixdof run)"});
  };
  find("time_s", &columns.time);
  find("total_aoa_deg", &columns.total_aoa);
  find("aoa_deg", &columns.aoa);
  find("sideslip_deg", &columns.sideslip);
  if (!issues.empty()) throw InputError(issues);
  return columns;
}


/// The problem name from summary.json ("problem": "..."), else the folder's name. It is a
/// gnuplot argument, never script text.
std::string RunName(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  const std::string key = "\"problem\": \"";
  for (std::string line; in && std::getline(in, line);) {
    const std::size_t at = line.find(key);
    if (at == std::string::npos) continue;
    const auto name = JsonString(line, at + key.size());
    if (name && !name->empty()) return *name;
  }
  fs::path normal = fs::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

}  // namespace

void SetUpPlotCommand(CLI::App& app, PlotOptions& options) {
  CLI::App* plot = app.add_subcommand(
      "plot", "Draw a result folder of `sixdof run` with gnuplot (PNG and SVG): total angle of "
              "attack with the resonance crossings, the resonance diagram, the alpha-beta rosette. "
              "Also the folders of `sixdof fit` (measured against fitted, residuals) and of "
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
  PlotInput input;
  input.title = RunName(dir);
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
    if (!input.resonance)
      std::cout << "sixdof plot: no resonance.csv in " << dir.string()
                << ": no resonance marks or diagram (run with --resonance, or set [analysis] "
                   "resonance = true)\n";
  }
  return kExitOk;
}

}  // namespace sixdof::cli
