#include "montecarlo/metric_statistics.h"

#include <cmath>

namespace sixdof {

StudyStatistics ComputeStatistics(const MonteCarloStudy& study,
                                  const std::vector<SampleRecord>& records) {
  StudyStatistics s;
  const double confidence = study.spec().confidence;
  constexpr PointStatus kOrder[] = {
      PointStatus::kOk,           PointStatus::kInvalidPoint,    PointStatus::kSimulationFailed,
      PointStatus::kMissingSample, PointStatus::kNonFiniteMetric, PointStatus::kNonFiniteDerivative,
      PointStatus::kError};
  for (const PointStatus status : kOrder) {
    std::size_t count = 0;
    for (const SampleRecord& r : records) count += r.status == status;
    if (count > 0 || status == PointStatus::kOk) s.by_status.emplace_back(ToString(status), count);
    if (status != PointStatus::kOk) s.failed += count;
  }
  for (const SampleRecord& r : records) {
    if (!r.ok()) continue;
    s.ok_indices.push_back(r.index);
    s.ok_inputs.push_back(study.Inputs(r.index));
  }
  const std::size_t inputs = study.design().input_count();
  const std::vector<MetricSpec>& metrics = study.metrics();
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    MetricStatistics m;
    m.name = metrics[k].name;
    for (const SampleRecord& r : records) {
      if (r.ok()) m.values.push_back(r.metrics[k]);
    }
    m.summary = Summarize(m.values, confidence);
    if (k < study.spec().metrics.size()) {
      const MonteCarloMetricSpec& spec = study.spec().metrics[k];
      m.above_limit = spec.above;
      m.below_limit = spec.below;
      if (spec.above) m.above = ExceedanceProbability(m.values, *spec.above, true, confidence);
      if (spec.below) m.below = ExceedanceProbability(m.values, *spec.below, false, confidence);
    }
    double best = -1.0;
    for (std::size_t i = 0; i < inputs; ++i) {
      std::vector<double> x;
      for (const auto& row : s.ok_inputs) x.push_back(row[i]);
      const double rho = m.values.size() >= 3 ? SpearmanCorrelation(x, m.values) : NAN;
      m.rank_correlation.push_back(rho);
      if (std::isfinite(rho) && std::abs(rho) > best) {
        best = std::abs(rho);
        m.influential_input = static_cast<int>(i);
      }
    }
    s.metrics.push_back(std::move(m));
  }
  return s;
}

}  // namespace sixdof
