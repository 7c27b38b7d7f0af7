#pragma once
// The figures of `sixdof plot MONTECARLO_RESULT_DIR` for a folder written by `sixdof montecarlo`
// (it holds samples.csv and statistics.json), each as PNG and SVG with the gnuplot script
// beside it, titled with the study's name (the folder's name):
//   impact_dispersion   the ok samples' impact points (east, north) at equal axis scales, the
//                       1/2/3-sigma ellipses of ellipses.csv (Monte Carlo solid, linear
//                       analysis dashed), the mean point and the CEP circle of point.csv; only
//                       when samples.csv has the impact_north_m and impact_east_m columns
//   histogram_<k>       the ok samples of metric k (1-based, the row of summary.csv) with its
//                       percentiles 1/5/50/95/99 and its limits (above/below) as vertical lines
//   running_mean_<k>    metric k's running mean with its confidence band (running_mean.csv)
//   influence_<k>       metric k against its most influential input (largest |Spearman rho|);
//                       not without inputs
// Figures of a metric without an ok sample are left out. File names hold only these stems and
// numbers, never text from the folder; names and paths are gnuplot arguments (PlotScript).
// plot_command.cc calls RunMonteCarloPlots when it finds samples.csv and statistics.json;
// `sixdof montecarlo` calls WriteMonteCarloPlots after writing its result.

#include <filesystem>
#include <string>
#include <vector>

#include "cli/plot_scripts.h"

namespace sixdof::cli {

/// Whether `dir` holds the results of `sixdof montecarlo` (samples.csv and statistics.json).
bool IsMonteCarloResultDir(const std::filesystem::path& dir);

/// The scripts for a Monte Carlo folder, writing into `out_dir` (reads samples.csv once,
/// summary.csv, the header of running_mean.csv, and ellipses.csv and point.csv when present;
/// InputError naming the file and what was expected when they are missing or malformed).
std::vector<PlotScript> MakeMonteCarloPlotScripts(const std::filesystem::path& dir,
                                                  const std::filesystem::path& out_dir);

/// Writes and runs the scripts (default out_dir: dir/plots); exit code as RunPlotCommand.
int RunMonteCarloPlots(const std::filesystem::path& dir, const std::string& out_dir,
                       const std::string& gnuplot, bool quiet);

/// The plots of `sixdof montecarlo` into dir/plots: without a runnable `gnuplot`, one line on
/// stderr (unless `quiet`) and kExitInputError; else RunMonteCarloPlots(dir, "", "gnuplot",
/// quiet = true), since the command prints the plots folder itself. Never throws: an error is printed and gives kExitFailure, so that the caller, whose
/// result is already written, does not fail on its plots.
int WriteMonteCarloPlots(const std::filesystem::path& dir, bool quiet);

}  // namespace sixdof::cli
