#pragma once
// `sixdof plot` on a folder of `sixdof optimize` (and the plots optimize draws itself), with
// gnuplot like every figure of sixdof:
//
//   total_aoa     the initial design's and the optimum's total angle of attack against time
//                 (trajectory_initial.csv, trajectory.csv), their peaks in the legend
//   convergence   the objective per iteration of each start (optimization.csv)
//   validation    robust design: the empirical distribution of the first metric over the
//                 validation samples, per design (validation.csv)
//   trajectory, speed, spin   the optimum's flight figures (cli/plot_scripts.h)

#include <filesystem>
#include <string>

namespace sixdof::cli {

/// A folder holding optimization.json, optimization.csv and trajectory_initial.csv.
bool IsOptimizationResultDir(const std::filesystem::path& dir);

/// Draws the figures into `out_dir` (default dir/plots); exit code as RunGnuplotScripts.
int RunOptimizationPlots(const std::filesystem::path& dir, const std::filesystem::path& out_dir,
                         const std::string& gnuplot, bool quiet);

}  // namespace sixdof::cli
