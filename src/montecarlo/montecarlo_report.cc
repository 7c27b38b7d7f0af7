#include "montecarlo/montecarlo_report.h"

#include "sixdof/core/provenance.h"
#include <cmath>

#include "sixdof/core/format_number.h"
#include "sixdof/core/json_writer.h"

namespace sixdof {
namespace {

std::string Num(double v) { return std::isfinite(v) ? FormatNumber(v) : "NaN"; }

void WriteInterval(JsonWriter& j, std::string_view key, double lower, double upper) {
  j.BeginArray(key).Number(lower).Number(upper).EndArray();
}

void WriteProportion(JsonWriter& j, const char* side, double limit, const Proportion& p) {
  j.BeginObject();
  j.Number(side, limit).Number("probability", p.estimate).Integer("count", static_cast<long long>(p.k));
  j.Integer("of", static_cast<long long>(p.n));
  WriteInterval(j, "clopper_pearson", p.lower, p.upper);
  WriteInterval(j, "wilson", p.wilson_lower, p.wilson_upper);
  j.EndObject();
}

void WriteMetric(JsonWriter& j, const MonteCarloStudy& study, const MetricStatistics& m,
                 std::size_t k, const LinearCovariance* linear) {
  const SampleSummary& s = m.summary;
  j.BeginObject().String("name", m.name).Integer("n", static_cast<long long>(s.n));
  j.Number("mean", s.mean);
  WriteInterval(j, "mean_interval", s.mean_lower, s.mean_upper);
  j.Number("std", s.std_dev).Number("min", s.min).Number("max", s.max);
  j.BeginArray("percentiles");
  for (const PercentileEstimate& p : s.percentiles) {
    j.BeginObject().Number("p", p.p).Number("value", p.value);
    WriteInterval(j, "interval", p.lower, p.upper);
    j.Number("coverage", p.coverage).EndObject();
  }
  j.EndArray();
  j.BeginArray("exceedance");
  if (m.above) WriteProportion(j, "above", *m.above_limit, *m.above);
  if (m.below) WriteProportion(j, "below", *m.below_limit, *m.below);
  j.EndArray();
  j.BeginObject("rank_correlation");
  for (std::size_t i = 0; i < m.rank_correlation.size(); ++i) {
    j.Number(study.design().input_names()[i], m.rank_correlation[i]);
  }
  j.EndObject();
  if (m.influential_input >= 0) {
    j.String("most_influential_input", study.design().input_names()[m.influential_input]);
  }
  if (linear != nullptr && linear->ok()) {
    j.BeginObject("linear").Number("nominal", linear->metrics[k]);
    j.Number("std", std::sqrt(std::max(0.0, linear->covariance[k][k]))).EndObject();
  }
  j.EndObject();
}

void WriteDispersion(JsonWriter& j, std::string_view key, const PointDispersion& d, bool sample) {
  j.BeginObject(key);
  if (sample) j.Integer("n", static_cast<long long>(d.n));
  j.Number("mean_north_m", d.mean.north_m).Number("mean_east_m", d.mean.east_m);
  j.BeginArray("covariance_m2");
  j.BeginArray().Number(d.covariance.nn).Number(d.covariance.ne).EndArray();
  j.BeginArray().Number(d.covariance.ne).Number(d.covariance.ee).EndArray();
  j.EndArray();
  j.BeginArray("ellipses");
  for (const Ellipse& e : d.ellipses) {
    j.BeginObject().Number("k_sigma", e.k).Number("semi_major_m", e.semi_major_m);
    j.Number("semi_minor_m", e.semi_minor_m).Number("major_axis_azimuth_deg", e.azimuth_deg);
    j.Number("probability", e.probability).EndObject();
  }
  j.EndArray();
  if (sample) j.Number("cep_m", d.cep_empirical_m);
  j.Number("cep_normal_m", d.cep_normal_m);
  j.EndObject();
}

}  // namespace

std::optional<PointReport> MakePointReport(const MonteCarloStudy& study, const StudyStatistics& s,
                                           const LinearCovariance* linear) {
  if (study.north_metric() < 0) return std::nullopt;
  const auto& north = s.metrics[study.north_metric()].values;
  const auto& east = s.metrics[study.east_metric()].values;
  PointReport report;
  report.montecarlo = Disperse2D(north, east);
  report.cep_m = report.montecarlo.cep_empirical_m;
  if (linear != nullptr && linear->ok()) {
    const std::size_t n = study.north_metric(), e = study.east_metric();
    PointDispersion d;
    d.n = 0;
    d.mean = {linear->metrics[n], linear->metrics[e]};
    d.covariance = {linear->covariance[n][n], linear->covariance[n][e], linear->covariance[e][e]};
    for (int k = 1; k <= 3; ++k) d.ellipses[k - 1] = EllipseFromCovariance(d.covariance, k);
    d.cep_normal_m = CepFromCovariance(d.covariance);
    d.cep_empirical_m = NAN;
    report.linear = d;
  }
  return report;
}

std::string FormatStatisticsJson(const MonteCarloStudy& study, const StudyStatistics& s,
                                 const std::optional<PointReport>& point,
                                 const LinearCovariance* linear, bool only) {
  const MonteCarloSpec& spec = study.spec();
  JsonWriter j;
  j.BeginObject();
  j.BeginObject("program").String("name", "sixdof").String("version", SIXDOF_VERSION).EndObject();
  WriteProvenance(j);
  j.String("study", spec.name).String("generator", "philox4x32-10");
  j.Integer("seed", static_cast<long long>(spec.seed));
  j.Integer("samples", static_cast<long long>(s.ok_indices.size() + s.failed));
  j.Bool("only", only).Number("confidence", spec.confidence);
  j.BeginObject("status");
  for (const auto& [status, count] : s.by_status) j.Integer(status, static_cast<long long>(count));
  j.EndObject().Integer("failed", static_cast<long long>(s.failed));
  j.BeginArray("inputs");
  for (const std::string& name : study.design().input_names()) j.String({}, name);
  j.EndArray();
  j.BeginArray("metrics");
  for (std::size_t k = 0; k < s.metrics.size(); ++k) WriteMetric(j, study, s.metrics[k], k, linear);
  j.EndArray();
  if (point) {
    j.BeginObject("point");
    WriteDispersion(j, "montecarlo", point->montecarlo, true);
    if (point->linear) WriteDispersion(j, "linear", *point->linear, false);
    j.EndObject();
  }
  if (linear != nullptr) {
    j.BeginObject("linear").String("status", ToString(linear->status));
    if (!linear->ok()) j.String("message", linear->message);
    j.Integer("jet_simulations", linear->jet_simulations);
    j.Integer("double_simulations", linear->double_simulations);
    j.BeginObject("derivatives");
    for (std::size_t i = 0; i < linear->path_method.size(); ++i) {
      j.String(study.evaluator().space()[i].name, linear->path_method[i]);
    }
    j.EndObject().EndObject();
  }
  j.EndObject();
  return j.str();
}

std::string FormatEllipsesCsv(const PointReport& point) {
  std::string text = "source,k_sigma,north_m,east_m\n";
  const auto add = [&](const char* source, const PointDispersion& d) {
    for (const Ellipse& e : d.ellipses) {
      if (!std::isfinite(e.semi_major_m)) continue;
      for (const NorthEast& p : EllipseOutline(d.mean, e)) {
        text += std::string(source) + "," + Num(e.k) + "," + Num(p.north_m) + "," + Num(p.east_m) + "\n";
      }
    }
  };
  add("montecarlo", point.montecarlo);
  if (point.linear) add("linear", *point.linear);
  return text;
}

std::string FormatPointCsv(const PointReport& point) {
  std::string text = "source,mean_north_m,mean_east_m,cep_m\n";
  const PointDispersion& m = point.montecarlo;
  text += "montecarlo," + Num(m.mean.north_m) + "," + Num(m.mean.east_m) + "," + Num(m.cep_empirical_m) + "\n";
  if (point.linear) {
    const PointDispersion& l = *point.linear;
    text += "linear," + Num(l.mean.north_m) + "," + Num(l.mean.east_m) + "," + Num(l.cep_normal_m) + "\n";
  }
  return text;
}

}  // namespace sixdof
