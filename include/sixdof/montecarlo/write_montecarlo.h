#pragma once
// The files of `sixdof montecarlo` (README "Monte Carlo"):
//   samples.csv          one row per sample: index, every input, status, every metric, message
//   statistics.json      per metric: n, mean (confidence interval), standard deviation,
//                        min/max, percentiles 1/5/50/95/99 (order-statistic intervals),
//                        exceedance probabilities (Clopper-Pearson intervals), Spearman rank
//                        correlation with every input; failures counted by status; the
//                        dispersion point's mean, covariance, 1/2/3-sigma ellipses and CEP;
//                        and, with the linear analysis, its sigmas and ellipses beside them
//   ellipses.csv         the ellipses' outlines (source, k, north_m, east_m) for plots
//   running_mean.csv     every metric's running mean and its confidence band by sample count
//   linear.csv           (linear analysis) d(metric)/d(input) at the nominal point
//   montecarlo.resolved.toml
// Everything is computed from the records sorted by index, so the files do not depend on the
// thread or rank count.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "sixdof/core/output_set.h"
#include "sixdof/montecarlo/linear_covariance.h"
#include "sixdof/montecarlo/montecarlo_study.h"

namespace sixdof {

/// What the command prints.
struct MonteCarloSummary {
  std::size_t samples = 0;
  std::size_t failed = 0;
  std::map<std::string, std::size_t> by_status;
  struct Metric {
    std::string name;
    double mean = 0.0, std_dev = 0.0, p99 = 0.0;
    double linear_std_dev = -1.0;  ///< < 0: no linear analysis
    std::vector<std::string> exceedance;  ///< "P(> 2) = 0.031 [0.02, 0.045]"
  };
  std::vector<Metric> metrics;
  double cep_m = -1.0;  ///< < 0: no point
};

/// Adds the files; `linear` may be null. `only`: the samples were a subset (--only).
MonteCarloSummary AddMonteCarloFiles(const MonteCarloStudy& study,
                                     const std::vector<SampleRecord>& records,
                                     const LinearCovariance* linear, bool only,
                                     OutputSet* out);

/// samples.csv alone (also for tests of --only and --resume).
std::string FormatSamplesCsv(const MonteCarloStudy& study, const std::vector<SampleRecord>& records);

}  // namespace sixdof
