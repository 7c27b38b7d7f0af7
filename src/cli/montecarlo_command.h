#pragma once
// `sixdof montecarlo MC.toml [--out DIR] [--samples N] [--threads N] [--seed S] [--resume]
//  [--only I,J,...] [--linear] [--set key.path=value]... [--quiet]`: the dispersion analysis
// of a Monte Carlo file (montecarlo/montecarlo_spec.h), on threads and, under mpirun, on MPI
// ranks (rank 0 reads the files and writes the results; the other ranks read the resolved
// study it sends). Writes montecarlo/write_montecarlo.h's files into DIR (default
// results/<name>/) and, with gnuplot, plots/. Progress on stderr.
// Exit 0 every sample ok; 2 bad input (nothing written); 3 some samples (or the linear
// analysis) failed: the files are written, with the statuses; 130/143 interrupted (the
// journal is kept: --resume continues).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct MonteCarloOptions {
  InputPolicyFlags input;
  std::string file;
  std::string out_dir;
  long samples = -1;  ///< > 0: replaces [montecarlo] samples
  long seed = -1;     ///< >= 0: replaces [montecarlo] seed
  int threads = 0;    ///< 0: every core
  long block = -1;    ///< > 0: replaces [montecarlo] block
  bool resume = false;
  std::string only;   ///< "17,942": only these samples
  bool linear = false;
  bool no_plots = false;
  std::vector<std::string> set_overrides;
  bool quiet = false;
};

void SetUpMonteCarloCommand(CLI::App& app, MonteCarloOptions& options);
int RunMonteCarloCommand(const MonteCarloOptions& options);

}  // namespace sixdof::cli
