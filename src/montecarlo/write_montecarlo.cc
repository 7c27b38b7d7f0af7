// The CSV files of a Monte Carlo result and the entry point that adds them all; the JSON
// statistics and the dispersion point are montecarlo_statistics_json.cc's.

#include "sixdof/montecarlo/write_montecarlo.h"

#include <cmath>
#include <cstdio>

#include "montecarlo/metric_statistics.h"
#include "montecarlo/montecarlo_report.h"
#include "sixdof/core/format_number.h"
#include "sixdof/montecarlo/montecarlo_schema.h"
#include "sixdof/montecarlo/special_functions.h"

namespace sixdof {
namespace {

/// A CSV field: quoted when it holds a comma, quote or line break.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Num(double v) { return std::isfinite(v) ? FormatNumber(v) : "NaN"; }
std::string Optional(const std::optional<double>& v) { return v ? Num(*v) : ""; }

/// One row per metric, for the plots: its column in samples.csv, moments, percentiles, limits
/// and the most influential input.
std::string FormatSummaryCsv(const MonteCarloStudy& study, const StudyStatistics& s) {
  const std::size_t inputs = study.design().input_count();
  std::string text =
      "metric,column,n,mean,std,p1,p5,p50,p95,p99,above,below,influential_input,"
      "influential_column,rank_correlation\n";
  for (std::size_t k = 0; k < s.metrics.size(); ++k) {
    const MetricStatistics& m = s.metrics[k];
    text += CsvField(m.name) + "," + std::to_string(inputs + 3 + k) + "," +
            std::to_string(m.summary.n) + "," + Num(m.summary.mean) + "," + Num(m.summary.std_dev);
    for (const PercentileEstimate& p : m.summary.percentiles) text += "," + Num(p.value);
    text += "," + Optional(m.above_limit) + "," + Optional(m.below_limit);
    if (m.influential_input >= 0) {
      const std::size_t i = static_cast<std::size_t>(m.influential_input);
      text += "," + CsvField(study.design().input_names()[i]) + "," + std::to_string(i + 2) + "," +
              Num(m.rank_correlation[i]);
    } else {
      text += ",,,";
    }
    text += "\n";
  }
  return text;
}

/// Every metric's running mean over the ok samples (index order) with its Student t band
/// (Welford's update), at about 400 sample counts from 2 to all.
std::string FormatRunningMeanCsv(const StudyStatistics& s, double confidence) {
  std::string text = "samples";
  for (const MetricStatistics& m : s.metrics) {
    text += "," + CsvField(m.name + "_mean") + "," + CsvField(m.name + "_ci_low") + "," +
            CsvField(m.name + "_ci_high");
  }
  text += "\n";
  const std::size_t n = s.ok_indices.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 400);
  std::vector<std::string> rows;
  std::vector<double> mean(s.metrics.size(), 0.0), m2(s.metrics.size(), 0.0);
  for (std::size_t count = 1; count <= n; ++count) {
    const bool print = count >= 2 && (count % stride == 0 || count == n);
    std::string row = print ? std::to_string(count) : "";
    const double t = print ? StudentTQuantile(0.5 * (1.0 + confidence), count - 1.0) : 0.0;
    for (std::size_t k = 0; k < s.metrics.size(); ++k) {
      const double x = s.metrics[k].values[count - 1];
      const double delta = x - mean[k];
      mean[k] += delta / static_cast<double>(count);
      m2[k] += delta * (x - mean[k]);
      if (!print) continue;
      const double half = t * std::sqrt(m2[k] / (count - 1.0) / static_cast<double>(count));
      row += "," + Num(mean[k]) + "," + Num(mean[k] - half) + "," + Num(mean[k] + half);
    }
    if (print) text += row + "\n";
  }
  return text;
}

/// d(metric)/d(input) at the nominal point, one row per metric.
std::string FormatLinearCsv(const MonteCarloStudy& study, const LinearCovariance& linear) {
  std::string text = "metric,nominal,linear_std";
  for (const std::string& name : study.design().input_names()) text += ",d/d(" + CsvField(name) + ")";
  text += "\n";
  for (std::size_t k = 0; k < study.metrics().size() && linear.ok(); ++k) {
    text += CsvField(study.metrics()[k].name) + "," + Num(linear.metrics[k]) + "," +
            Num(std::sqrt(std::max(0.0, linear.covariance[k][k])));
    for (const double d : linear.jacobian[k]) text += "," + Num(d);
    text += "\n";
  }
  return text;
}

}  // namespace

std::string FormatSamplesCsv(const MonteCarloStudy& study, const std::vector<SampleRecord>& records) {
  std::string text = "sample";
  for (const std::string& name : study.design().input_names()) text += "," + CsvField(name);
  text += ",status";
  for (const MetricSpec& m : study.metrics()) text += "," + CsvField(m.name);
  text += ",steps,message\n";
  for (const SampleRecord& r : records) {
    text += std::to_string(r.index);
    for (const double x : study.Inputs(r.index)) text += "," + Num(x);
    text += ",";
    text += ToString(r.status);
    for (const double m : r.metrics) text += "," + Num(m);
    text += "," + std::to_string(r.steps) + "," + CsvField(r.message) + "\n";
  }
  return text;
}

MonteCarloSummary AddMonteCarloFiles(const MonteCarloStudy& study,
                                     const std::vector<SampleRecord>& records,
                                     const LinearCovariance* linear, bool only, OutputSet* out) {
  const StudyStatistics s = ComputeStatistics(study, records);
  const std::optional<PointReport> point = MakePointReport(study, s, linear);
  out->Add("samples.csv", FormatSamplesCsv(study, records));
  out->Add("statistics.json", FormatStatisticsJson(study, s, point, linear, only));
  out->Add("summary.csv", FormatSummaryCsv(study, s));
  out->Add("running_mean.csv", FormatRunningMeanCsv(s, study.spec().confidence));
  if (point) {
    out->Add("ellipses.csv", FormatEllipsesCsv(*point));
    out->Add("point.csv", FormatPointCsv(*point));
  }
  if (linear != nullptr) out->Add("linear.csv", FormatLinearCsv(study, *linear));
  out->Add("montecarlo.resolved.toml", FormatResolvedMonteCarlo(study.spec()));

  MonteCarloSummary summary;
  summary.samples = records.size();
  summary.failed = s.failed;
  for (const auto& [status, count] : s.by_status) summary.by_status[status] = count;
  for (std::size_t k = 0; k < s.metrics.size(); ++k) {
    const MetricStatistics& m = s.metrics[k];
    MonteCarloSummary::Metric line;
    line.name = m.name;
    line.mean = m.summary.mean;
    line.std_dev = m.summary.std_dev;
    line.p99 = m.summary.percentiles[4].value;
    if (linear != nullptr && linear->ok()) line.linear_std_dev = std::sqrt(std::max(0.0, linear->covariance[k][k]));
    for (const auto& [p, sign, limit] : {std::tuple{m.above, ">", m.above_limit},
                                         std::tuple{m.below, "<", m.below_limit}}) {
      if (!p) continue;
      char text[256];
      std::snprintf(text, sizeof text, "P(%s %s %.6g) = %.4g, %.0f %% interval [%.4g, %.4g] (%zu of %zu)",
                    m.name.c_str(), sign, *limit, p->estimate, 100.0 * study.spec().confidence,
                    p->lower, p->upper, p->k, p->n);
      line.exceedance.push_back(text);
    }
    summary.metrics.push_back(std::move(line));
  }
  if (point) summary.cep_m = point->cep_m;
  return summary;
}

}  // namespace sixdof
