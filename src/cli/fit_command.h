#pragma once
// `sixdof fit FIT.toml [--out DIR] [--solver NAME] [--max-iterations N] [--threads N] [--quiet]`:
// fits the parameters of a fit file (identification/fit_spec.h) to its measurements and
// writes, in DIR (default results/<fit name>/): fit.json, residuals.csv, and per flight
// flights/<name>/trajectory.csv (the fitted flight) and flights/<name>/fitted.toml (its base
// problem with the estimates written in). Progress per iteration on stderr.
// Exit 0 converged; 2 bad input (nothing written); 3 not converged, solver failure or a
// rank-deficient problem (the files are written, fit.json says why).

#include <string>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct FitCommandOptions {
  InputPolicyFlags input;  ///< --allow-outside-paths, --max-input-bytes
  std::string fit_file;
  std::string out_dir;
  std::string solver;      ///< overrides [fit] solver: levenberg_marquardt or dogleg
  int max_iterations = -1;  ///< overrides [fit] max_iterations when >= 0
  int threads = 0;          ///< overrides [fit] threads when > 0
  bool quiet = false;
  bool verbose = false;  ///< --verbose: every iteration's line
};

void SetUpFitCommand(CLI::App& app, FitCommandOptions& options);
int RunFitCommand(const FitCommandOptions& options);

}  // namespace sixdof::cli
