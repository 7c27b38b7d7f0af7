#pragma once
// The statistics of every metric over the ok samples, computed once for all the Monte Carlo
// files (statistics.json, summary.csv, running_mean.csv) from the records sorted by index.

#include <optional>
#include <string>
#include <vector>

#include "sixdof/montecarlo/montecarlo_study.h"
#include "sixdof/montecarlo/statistics.h"

namespace sixdof {

struct MetricStatistics {
  std::string name;
  std::vector<double> values;  ///< of the ok samples, in index order
  SampleSummary summary;
  std::optional<Proportion> above;  ///< P(metric > above)
  std::optional<Proportion> below;
  std::optional<double> above_limit, below_limit;
  std::vector<double> rank_correlation;  ///< Spearman, with every input
  int influential_input = -1;            ///< largest |rank correlation|; -1 without inputs
};

struct StudyStatistics {
  std::vector<std::uint64_t> ok_indices;
  std::vector<std::vector<double>> ok_inputs;  ///< [sample][input]
  std::vector<MetricStatistics> metrics;
  std::size_t failed = 0;
  std::vector<std::pair<std::string, std::size_t>> by_status;  ///< every status seen, in enum order
};

StudyStatistics ComputeStatistics(const MonteCarloStudy& study,
                                  const std::vector<SampleRecord>& records);

}  // namespace sixdof
