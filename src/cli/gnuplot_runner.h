#pragma once
// Running the scripts of `sixdof plot` with gnuplot, without a shell (cli/process.h):
// `gnuplot -c <name>.gp args...`, and writing the figures as one set (core/output_set.h).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli/plot_scripts.h"

namespace sixdof::cli {

/// Checks that `gnuplot` runs (else prints how to install it and returns kExitInputError
/// before anything is written), then runs every script in a private temporary folder (each
/// script's ARG3, its output stem, pointed there) and writes the scripts and their PNG and SVG
/// into `out_dir` as one OutputSet: the folder is locked, a folder that holds files no sixdof
/// command wrote is refused (OutputFolderError, nothing overwritten), figures of an earlier
/// plot that this one does not draw are removed. Returns kExitOk, or kExitFailure with
/// gnuplot's output when a script fails (nothing written). Unless `quiet`, prints the figures.
int RunGnuplotScripts(const std::string& gnuplot, const std::filesystem::path& out_dir,
                      const std::vector<PlotScript>& scripts, bool quiet);

/// The plots that a command (`command`: "montecarlo", "optimize") draws after writing its
/// result: `draw` when gnuplot is installed, else one line saying how to get them. A failure
/// of the plots is reported and does not fail the command (its result is written). Returns
/// kExitOk when the plots were drawn.
int DrawPlotsAfter(const std::string& command, const std::function<int()>& draw, bool quiet);

}  // namespace sixdof::cli
