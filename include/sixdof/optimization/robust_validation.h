#pragma once
// Out-of-sample validation of a robust design: designs (the robust optimum, the nominal optimum
// of the same problem) re-flown on M independent dispersion samples (the [dispersion]
// validation seed, not the optimization's), so the user sees what robustness bought and how
// optimistic the N optimization samples were. Both designs see the same M draws (a paired
// comparison). Metrics: every statistical term's metric, then the Monte Carlo file's
// [[metrics]] not already among them, all unsmoothed (the exact peaks of the sampled flight).

#include <string>
#include <vector>

#include "sixdof/core/json_writer.h"
#include "sixdof/montecarlo/statistics.h"
#include "sixdof/optimization/optimization_spec.h"
#include "sixdof/study/distributor.h"
#include "sixdof/study/evaluator.h"

namespace sixdof {

struct ValidatedDesign {
  std::string name;             ///< "robust", "nominal"
  std::vector<double> x;        ///< the design
  std::vector<PointResult> samples;     ///< the M flights, in sample order
  std::vector<SampleSummary> summaries;  ///< per metric, over the samples that flew
  std::vector<double> cvar95;   ///< per metric: the empirical CVaR at 0.95
  std::size_t failures = 0;
};

struct RobustValidation {
  long samples = 0;
  std::uint64_t seed = 0;
  std::vector<MetricSpec> metrics;
  std::vector<ValidatedDesign> designs;
};

/// The nominal counterpart of a robust problem: every statistic replaced by the nominal
/// flight's metric (a chance constraint P(m > L) <= p by m <= L), same variables and solver.
OptimizationSpec NominalCounterpart(const OptimizationSpec& spec);

/// The metrics validated (see above).
std::vector<MetricSpec> ValidationMetrics(const OptimizationSpec& spec);

/// Flies `designs` (name, x) on the M validation samples on `distributor` (collective).
RobustValidation ValidateDesigns(const OptimizationSpec& spec,
                                 const std::vector<std::pair<std::string, std::vector<double>>>& designs,
                                 Distributor& distributor);

/// validation.csv: design, sample, status, one column per metric.
std::string FormatValidationCsv(const RobustValidation& validation);
/// The "validation" object of optimization.json: samples, seed, per design its x, failures and
/// per metric the summary (mean with interval, std, min/max, percentiles 1/5/50/95/99 with
/// their order-statistic intervals) and the CVaR at 0.95.
void WriteValidationJson(JsonWriter& j, const RobustValidation& validation);

}  // namespace sixdof
