#pragma once
// `sixdof measure PROBLEM.toml --columns c1,c2,... --sigma s1,s2,... --every DT[,DT2,...]
//  --seed N --out FILE.csv [--start T] [--end T] [--sigma-columns] [--set key.path=value]...`:
// samples a simulated flight with seeded Gaussian noise (identification/synthetic.h) and
// writes a measurement file that `sixdof fit` reads. Exit 2 on bad input (nothing written),
// 3 when the simulation fails.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct MeasureOptions {
  InputPolicyFlags input;  ///< --allow-outside-paths, --max-input-bytes
  std::string problem_file;
  std::string out_file;
  std::vector<std::string> columns;
  std::vector<double> sigma;
  std::vector<double> every_s;
  double start_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the initial time
  double end_s = std::numeric_limits<double>::quiet_NaN();    ///< NaN: the final time
  std::uint64_t seed = 1;
  bool sigma_columns = false;
  std::vector<std::string> set_overrides;
  bool quiet = false;
};

void SetUpMeasureCommand(CLI::App& app, MeasureOptions& options);
int RunMeasureCommand(const MeasureOptions& options);

}  // namespace sixdof::cli
