#include "sixdof/optimization/robust_validation.h"

#include <algorithm>
#include <cmath>

#include "sixdof/core/format_number.h"
#include "sixdof/optimization/dispersed_samples.h"
#include "sixdof/optimization/sample_statistics.h"

namespace sixdof {
namespace {

bool SameMetric(const MetricSpec& a, const MetricSpec& b) {
  return a.name == b.name && a.start_time_s == b.start_time_s && a.end_time_s == b.end_time_s &&
         a.min_altitude_m == b.min_altitude_m && a.max_altitude_m == b.max_altitude_m;
}

void AddUnique(std::vector<MetricSpec>& metrics, MetricSpec m) {
  m.smoothing = PeakSmoothing::kNone;
  for (const MetricSpec& k : metrics) {
    if (SameMetric(k, m)) return;
  }
  metrics.push_back(m);
}

/// A metric's values over the samples that flew.
std::vector<double> Values(const ValidatedDesign& d, std::size_t metric) {
  std::vector<double> values;
  for (const PointResult& r : d.samples) {
    if (r.ok() && std::isfinite(r.metrics[metric])) values.push_back(r.metrics[metric]);
  }
  return values;
}

}  // namespace

OptimizationSpec NominalCounterpart(const OptimizationSpec& spec) {
  OptimizationSpec nominal = spec;
  for (ObjectiveTermSpec& t : nominal.objective) t.statistic = StatisticSpec{};
  for (ConstraintSpec& c : nominal.constraints) {
    if (c.statistic.reduce == SampleReduce::kChance) c.upper = c.statistic.above;
    c.statistic = StatisticSpec{};
  }
  return nominal;
}

std::vector<MetricSpec> ValidationMetrics(const OptimizationSpec& spec) {
  std::vector<MetricSpec> metrics;
  for (const ObjectiveTermSpec& t : spec.objective) {
    if (!t.statistic.IsNominal()) AddUnique(metrics, t.metric);
  }
  for (const ConstraintSpec& c : spec.constraints) {
    if (!c.statistic.IsNominal()) AddUnique(metrics, c.metric);
  }
  for (const MonteCarloMetricSpec& m : spec.dispersion.inputs.metrics) AddUnique(metrics, m.metric);
  return metrics;
}

RobustValidation ValidateDesigns(const OptimizationSpec& spec,
                                 const std::vector<std::pair<std::string, std::vector<double>>>& designs,
                                 Distributor& distributor) {
  RobustValidation v;
  v.samples = spec.dispersion.validation_samples.value_or(0);
  v.seed = spec.dispersion.validation_seed.value_or(2);
  v.metrics = ValidationMetrics(spec);
  const DispersedSamples samples(spec.base, spec.dispersion.inputs, v.seed, v.samples, spec.variables, v.metrics);
  for (const auto& [name, x] : designs) {
    ValidatedDesign d;
    d.name = name;
    d.x = x;
    d.samples = samples.EvaluateAll(x, false, distributor);
    for (const PointResult& r : d.samples) d.failures += r.ok() ? 0 : 1;
    for (std::size_t m = 0; m < v.metrics.size(); ++m) {
      const std::vector<double> values = Values(d, m);
      d.summaries.push_back(Summarize(values));
      d.cvar95.push_back(values.empty() ? NAN : EmpiricalCvar(values, 0.95));
    }
    v.designs.push_back(std::move(d));
  }
  return v;
}

std::string FormatValidationCsv(const RobustValidation& v) {
  std::string text = "design,sample,status";
  for (const MetricSpec& m : v.metrics) text += "," + m.name;
  text += "\n";
  for (const ValidatedDesign& d : v.designs) {
    for (std::size_t s = 0; s < d.samples.size(); ++s) {
      const PointResult& r = d.samples[s];
      text += d.name + "," + std::to_string(s) + "," + ToString(r.status);
      for (std::size_t m = 0; m < v.metrics.size(); ++m) {
        text += ",";
        if (r.ok() && std::isfinite(r.metrics[m])) text += FormatNumber(r.metrics[m]);
      }
      text += "\n";
    }
  }
  return text;
}

void WriteValidationJson(JsonWriter& j, const RobustValidation& v) {
  j.BeginObject("validation").Integer("samples", v.samples).Integer("seed", static_cast<long long>(v.seed));
  j.BeginArray("designs");
  for (const ValidatedDesign& d : v.designs) {
    j.BeginObject().String("design", d.name).BeginArray("x");
    for (double x : d.x) j.Number(x);
    j.EndArray().Integer("failures", static_cast<long long>(d.failures)).BeginArray("metrics");
    for (std::size_t m = 0; m < v.metrics.size(); ++m) {
      const SampleSummary& s = d.summaries[m];
      j.BeginObject().String("metric", v.metrics[m].name).Integer("n", static_cast<long long>(s.n));
      j.Number("mean", s.mean);
      j.Number("mean_lower", s.mean_lower);
      j.Number("mean_upper", s.mean_upper);
      j.Number("std", s.std_dev);
      j.Number("min", s.min);
      j.Number("max", s.max);
      j.Number("cvar95", d.cvar95[m]);
      j.BeginArray("percentiles");
      for (const PercentileEstimate& p : s.percentiles) {
        j.BeginObject().Number("p", p.p);
        j.Number("value", p.value);
        j.Number("lower", p.lower);
        j.Number("upper", p.upper);
        j.EndObject();
      }
      j.EndArray().EndObject();
    }
    j.EndArray().EndObject();
  }
  j.EndArray().EndObject();
}

}  // namespace sixdof
