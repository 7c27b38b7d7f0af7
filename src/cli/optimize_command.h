#pragma once
// `sixdof optimize OPTIMIZE.toml [--out DIR] [--algorithm NAME] [--check-gradient]
//  [--polish NAME|none] [--multistart N] [--seed S] [--set key.path=value]... [--no-plots] [--quiet]`

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct OptimizeOptions {
  InputPolicyFlags input;  ///< --allow-outside-paths, --max-input-bytes
  std::string file;
  std::string out_dir;  ///< default results/<folder of the optimization file>/
  std::string algorithm;
  std::string polish;  ///< "none" removes the file's polish
  std::string gradient;
  bool check_gradient = false;
  double fd_step = 0.0;  ///< --fd-step; 0: the file's finite_difference_step
  int multistart = 0;
  long seed = -1;
  int max_iterations = -1;
  int threads = 0;  ///< of the dispersion samples; 0: every core
  long samples = -1;             ///< --samples: [dispersion] samples
  long validation_samples = -1;  ///< --validation-samples
  std::vector<std::string> set_overrides;
  bool no_plots = false;  ///< --no-plots: no gnuplot figures in plots/
  bool quiet = false;
  bool verbose = false;  ///< --verbose: every iteration's line
};

void SetUpOptimizeCommand(CLI::App& app, OptimizeOptions& options);
int RunOptimizeCommand(const OptimizeOptions& options);

}  // namespace sixdof::cli
