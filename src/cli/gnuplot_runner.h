#pragma once
// Writing the scripts of `sixdof plot` and running gnuplot on each, without a shell
// (cli/process.h): `gnuplot -c <out>/<name>.gp args...`.

#include <filesystem>
#include <string>
#include <vector>

#include "cli/plot_scripts.h"

namespace sixdof::cli {

/// Checks that `gnuplot` runs (else prints how to install it and returns kExitInputError
/// before anything is written), then writes every script into `out_dir` (created) and runs
/// it. Returns kExitOk, or kExitFailure with gnuplot's output when a script fails. Unless
/// `quiet`, prints the figures written.
int RunGnuplotScripts(const std::string& gnuplot, const std::filesystem::path& out_dir,
                      const std::vector<PlotScript>& scripts, bool quiet);

}  // namespace sixdof::cli
