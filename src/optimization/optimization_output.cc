#include "sixdof/optimization/optimization_output.h"

#include <cmath>

#include "sixdof/core/format_number.h"
#include "sixdof/core/json_writer.h"
#include "sixdof/core/provenance.h"

namespace sixdof {
namespace {

std::string CsvNumber(double v) { return std::isfinite(v) ? FormatNumber(v) : ""; }

void WriteMetricWindow(JsonWriter& j, const MetricSpec& m) {
  j.String("metric", m.name);
  if (m.reduce == MetricReduce::kMax || m.reduce == MetricReduce::kMin) {
    j.String("smoothing", ToString(m.smoothing));
    if (m.smoothing == PeakSmoothing::kSoftmax) j.Number("smoothing_width", m.smoothing_width);
    if (m.smoothing == PeakSmoothing::kPNorm) j.Number("p", m.p);
  }
  if (m.start_time_s) j.Number("start_time_s", *m.start_time_s);
  if (m.end_time_s) j.Number("end_time_s", *m.end_time_s);
  if (m.min_altitude_m) j.Number("min_altitude_m", *m.min_altitude_m);
  if (m.max_altitude_m) j.Number("max_altitude_m", *m.max_altitude_m);
}

/// A term's statistic and its parameters (those it uses).
void WriteStatistic(JsonWriter& j, const StatisticSpec& s) {
  j.String("statistic", ToString(s.reduce));
  for (const auto& [key, value] : {std::pair{"level", s.level}, std::pair{"k", s.k}, std::pair{"statistic_width", s.width},
                                   std::pair{"above", s.above}, std::pair{"probability", s.probability}}) {
    if (value) j.Number(key, *value);
  }
}

void WriteFlight(JsonWriter& j, std::string_view key, const FlightReport& r) {
  j.BeginObject(key);
  j.String("simulation_status", r.status);
  if (r.ok) {
    j.Number("flight_time_s", r.flight_time_s);
    j.Number("peak_total_aoa_deg", r.peak_total_aoa_deg);
    j.Number("peak_total_aoa_time_s", r.peak_time_s);
    if (r.peak_amplification) {
      j.Number("peak_amplification", *r.peak_amplification);
      j.Number("peak_amplification_time_s", *r.amplification_time_s);
      j.Number("trim_angle_deg_at_peak", *r.trim_angle_deg);
    }
    j.Number("final_spin_radps", r.final_spin_radps);
    j.Number("range_m", r.range_m);
  }
  j.EndObject();
}

}  // namespace

FlightReport MakeFlightReport(const Model<double>& model, const SimulationResult<double>& result) {
  FlightReport r;
  r.status = ToString(result.status);
  r.ok = result.ok() && result.samples.size() >= 2;
  if (result.samples.empty()) return r;
  r.time_s = SignalSeries("time_s", model, result);
  r.total_aoa_deg = SignalSeries("total_aoa_deg", model, result);
  if (!r.ok) return r;
  r.flight_time_s = r.time_s.back() - r.time_s.front();
  const PeakLocation peak = FindPeak(r.time_s, r.total_aoa_deg);
  r.peak_total_aoa_deg = peak.value;
  r.peak_time_s = peak.time_s;
  const std::vector<double> trim = SignalSeries("trim_angle_deg", model, result);
  if (!trim.empty() && trim.front() > 0.0) {
    std::vector<double> amplification(trim.size());
    for (std::size_t i = 0; i < trim.size(); ++i) amplification[i] = r.total_aoa_deg[i] / trim[i];
    const PeakLocation a = FindPeak(r.time_s, amplification);
    r.peak_amplification = a.value;
    r.amplification_time_s = a.time_s;
    std::size_t k = 0;
    while (k + 1 < r.time_s.size() && r.time_s[k + 1] <= a.time_s) ++k;
    r.trim_angle_deg = trim[k];
  }
  std::string unused;
  std::vector<MetricSpec> metrics = {*ParseMetricName("final_spin_radps", &unused),
                                     *ParseMetricName("range_m", &unused)};
  const std::vector<double> values = EvaluateMetrics(metrics, model, result);
  r.final_spin_radps = values[0];
  r.range_m = values[1];
  return r;
}

std::vector<double> ExactMetrics(const DesignProblem& problem, const Model<double>& model,
                                 const SimulationResult<double>& result) {
  std::vector<MetricSpec> metrics;
  for (const ObjectiveTermSpec& t : problem.spec().objective) metrics.push_back(t.metric);
  for (const ConstraintSpec& c : problem.spec().constraints) metrics.push_back(c.metric);
  for (MetricSpec& m : metrics) m.smoothing = PeakSmoothing::kNone;
  if (!result.ok()) return std::vector<double>(metrics.size(), NAN);
  return EvaluateMetrics(metrics, model, result);
}

std::string FormatOptimizationCsv(const DesignProblem& problem, const OptimizationResult& result) {
  const OptimizationSpec& spec = problem.spec();
  std::string text = "start,iteration,objective";
  for (const ConstraintSpec& c : spec.constraints) text += "," + c.metric.name;
  text += ",max_violation";
  for (int i = 0; i < problem.num_variables(); ++i) text += "," + problem.VariableName(static_cast<std::size_t>(i));
  text += ",gradient_norm,simulations\n";
  for (const IterationRecord& r : result.history) {
    text += std::to_string(r.start) + "," + std::to_string(r.iteration) + "," + CsvNumber(r.objective);
    for (double g : r.constraints) text += "," + CsvNumber(g);
    text += "," + CsvNumber(r.max_violation);
    for (double x : r.x) text += "," + CsvNumber(x);
    text += "," + CsvNumber(r.gradient_norm) + "," + std::to_string(r.simulations) + "\n";
  }
  return text;
}

namespace {

void WriteVariables(const OptimizationSpec& spec, const OptimizationResult& result, JsonWriter& j) {
  j.BeginArray("variables");
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const DesignVariableSpec& v = spec.variables[i];
    j.BeginObject().String("path", v.path).Number("value", result.x[i]).Number("initial", v.initial);
    j.Number("lower", v.lower);
    j.Number("upper", v.upper);
    j.Number("scale", v.scale);
    const std::string bound = BoundReached(v, result.x[i]);
    if (bound.empty()) j.Null("at_bound");
    else j.String("at_bound", bound);
    j.EndObject();
  }
  j.EndArray();
}

void WriteObjective(const DesignProblem& problem, const OptimizationResult& result,
                    const std::vector<double>& exact_initial, const std::vector<double>& exact_optimum,
                    JsonWriter& j) {
  const OptimizationSpec& spec = problem.spec();
  const Evaluation& e = result.optimum;
  const Evaluation& e0 = result.initial;
  j.BeginObject("objective");
  j.Number("value", e.ok ? problem.UserObjective(e) : NAN);
  j.Number("initial_value", e0.ok ? problem.UserObjective(e0) : NAN);
  j.BeginArray("terms");
  for (std::size_t k = 0; k < spec.objective.size(); ++k) {
    j.BeginObject();
    WriteMetricWindow(j, spec.objective[k].metric);
    WriteStatistic(j, spec.objective[k].statistic);
    j.String("label", spec.objective[k].statistic.Label(spec.objective[k].metric.name));
    j.Number("weight", spec.objective[k].weight);
    j.Number("value", e.ok ? e.metrics[k] : NAN);
    j.Number("initial_value", e0.ok ? e0.metrics[k] : NAN);
    j.Number("exact_value", exact_optimum[k]);
    j.Number("exact_initial_value", exact_initial[k]);
    j.EndObject();
  }
  j.EndArray().EndObject();
}

void WriteConstraints(const DesignProblem& problem, const OptimizationResult& result,
                      const std::vector<double>& exact_initial, const std::vector<double>& exact_optimum,
                      JsonWriter& j) {
  const OptimizationSpec& spec = problem.spec();
  const Evaluation& e = result.optimum;
  const Evaluation& e0 = result.initial;
  j.BeginArray("constraints");
  const double tol = 10.0 * spec.solver.constraint_tolerance;
  for (std::size_t c = 0; c < spec.constraints.size(); ++c) {
    const ConstraintSpec& k = spec.constraints[c];
    j.BeginObject();
    WriteMetricWindow(j, k.metric);
    j.String("label", k.Label());
    WriteStatistic(j, k.statistic);
    const std::optional<double> lower = k.LowerBound(), upper = k.UpperBound();
    if (lower) j.Number("lower", *lower);
    if (upper) j.Number("upper", *upper);
    j.Number("scale", k.scale);
    const double g = e.ok ? e.constraint_values[c] : NAN;
    j.Number("value", g);
    j.Number("initial_value", e0.ok ? e0.constraint_values[c] : NAN);
    j.Number("exact_value", exact_optimum[spec.objective.size() + c]);
    j.Number("exact_initial_value", exact_initial[spec.objective.size() + c]);
    const bool satisfied = std::isfinite(g) && (!lower || (*lower - g) / k.scale <= tol) &&
                           (!upper || (g - *upper) / k.scale <= tol);
    j.Bool("satisfied", satisfied);
    j.EndObject();
  }
  j.EndArray();
}

void WriteStarts(const DesignProblem& problem, const OptimizationResult& result, JsonWriter& j) {
  j.BeginArray("starts");
  for (const StartResult& s : result.starts) {
    j.BeginObject().Integer("start", s.start).String("status", ToString(s.status)).String("message", s.message);
    j.BeginArray("x0");
    for (double x : s.x0) j.Number(x);
    j.EndArray().BeginArray("x");
    for (double x : s.x) j.Number(x);
    j.EndArray();
    j.Number("objective", s.at_x.ok ? problem.UserObjective(s.at_x) : NAN);
    j.Number("max_violation", s.at_x.ok ? problem.MaxViolation(s.at_x) : NAN);
    j.Integer("iterations", s.iterations).EndObject();
  }
  j.EndArray();
}

}  // namespace

std::string FormatOptimizationJson(const DesignProblem& problem, const OptimizationResult& result,
                                   const FlightReport& initial, const FlightReport& optimum,
                                   const std::vector<double>& exact_initial,
                                   const std::vector<double>& exact_optimum,
                                   const RobustValidation* validation) {
  const OptimizationSpec& spec = problem.spec();
  JsonWriter j;
  j.BeginObject();
  j.BeginObject("program").String("name", "sixdof").String("version", SIXDOF_VERSION).EndObject();
  WriteProvenance(j);
  j.String("optimization", spec.name);
  j.String("base_problem", spec.base_source);
  j.String("solver", result.solver);
  j.String("algorithm", spec.solver.algorithm);
  if (!spec.solver.polish.empty()) j.String("polish", spec.solver.polish);
  j.String("gradient", spec.solver.gradient == GradientMethod::kAutomatic ? "ad" : "central_difference");
  j.String("status", ToString(result.status));
  j.String("message", result.message);
  j.Integer("iterations", result.iterations);
  j.Integer("simulations", result.simulations);
  j.Integer("jet_simulations", problem.jet_simulations());
  j.Integer("failed_evaluations", problem.failures());
  j.Number("wall_time_s", result.wall_time_s);
  j.String("sense", spec.maximize ? "maximize" : "minimize");
  WriteVariables(spec, result, j);
  WriteObjective(problem, result, exact_initial, exact_optimum, j);
  WriteConstraints(problem, result, exact_initial, exact_optimum, j);
  WriteStarts(problem, result, j);
  j.Integer("best_start", result.best_start);
  j.BeginArray("failure_log");
  for (const std::string& m : problem.failure_messages()) j.String({}, m);
  j.EndArray();
  WriteFlight(j, "initial_flight", initial);
  WriteFlight(j, "optimal_flight", optimum);
  if (const DispersedSamples* samples = problem.samples()) {
    j.BeginObject("dispersion").Integer("samples", static_cast<long long>(samples->size()))
        .Integer("seed", static_cast<long long>(samples->seed()))
        .Integer("sample_simulations", problem.sample_simulations()).EndObject();
  }
  if (validation != nullptr) WriteValidationJson(j, *validation);
  j.EndObject();
  return j.str();
}

}  // namespace sixdof
