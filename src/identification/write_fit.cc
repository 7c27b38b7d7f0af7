#include "sixdof/identification/write_fit.h"

#include "sixdof/core/format_number.h"
#include "sixdof/core/json_writer.h"
#include "sixdof/core/provenance.h"
#include "sixdof/identification/fit_schema.h"
#include "sixdof/problem/write_problem.h"
#include "sixdof/problem/write_results.h"
#include "sixdof/study/run_problem.h"

namespace sixdof {
namespace {

void WriteParameters(const FitSummary& s, JsonWriter& j) {
  j.BeginArray("parameters");
  for (const ParameterEstimate& p : s.parameters) {
    j.BeginObject();
    j.String("name", p.name).String("path", p.path);
    if (p.paths.size() > 1) {
      j.BeginArray("tied_paths");
      for (const std::string& path : p.paths) j.String({}, path);
      j.EndArray();
    }
    if (p.flight.empty()) j.Null("flight"); else j.String("flight", p.flight);
    j.Number("initial", p.initial).Number("estimate", p.estimate).Number("std_error", p.std_error);
    if (p.lower) j.Number("lower", *p.lower); else j.Null("lower");
    if (p.upper) j.Number("upper", *p.upper); else j.Null("upper");
    j.Bool("at_bound", p.at_bound);
    j.EndObject();
  }
  j.EndArray();
}

void WriteCovariance(const FitSummary& s, JsonWriter& j) {
  j.BeginObject("covariance");
  j.Bool("available", s.covariance_available);
  j.String("message", s.covariance_message);
  j.Number("condition_number", s.condition_number);
  j.BeginArray("unidentifiable_parameters");
  for (const std::string& name : s.unidentifiable) j.String({}, name);
  j.EndArray();
  j.EndObject();

  j.BeginObject("identifiability").String("status", s.identifiability);
  j.BeginArray("warnings");
  for (const std::string& w : s.identifiability_warnings) j.String({}, w);
  j.EndArray();
  j.EndObject();

  j.BeginArray("correlation");
  if (s.covariance_available) {
    for (Eigen::Index r = 0; r < s.correlation.rows(); ++r) {
      j.BeginArray();
      for (Eigen::Index c = 0; c < s.correlation.cols(); ++c) j.Number(s.correlation(r, c));
      j.EndArray();
    }
  }
  j.EndArray();
}

void WriteStatistics(const FitSummary& s, JsonWriter& j) {
  j.BeginArray("residual_statistics");
  for (const ObservableStatistics& st : s.statistics) {
    j.BeginObject();
    j.String("flight", st.flight).String("column", st.column).Integer("count", st.count);
    j.String("sigma_source", st.sigma_estimated ? "estimated" : "given").Number("sigma", st.sigma);
    j.Number("rms", st.rms).Number("max_abs", st.max_abs);
    j.Number("rms_normalized", st.rms_normalized).Number("max_abs_normalized", st.max_abs_normalized);
    j.EndObject();
  }
  j.EndArray();
}

}  // namespace

std::string FormatFitJson(const FitSpec& spec, const FitSummary& s) {
  JsonWriter j;
  j.BeginObject();
  j.BeginObject("program").String("name", "sixdof").String("version", SIXDOF_VERSION).EndObject();
  WriteProvenance(j);
  j.String("fit", spec.name);
  j.String("fit_file", spec.source_file);
  j.String("solver", ToString(spec.options.solver));
  j.BeginObject("loss").String("type", ToString(spec.options.loss));
  if (spec.options.loss != RobustLoss::kNone) j.Number("scale_sigma", spec.options.loss_scale);
  j.EndObject();
  j.String("termination", s.termination);
  j.Bool("converged", s.converged);
  j.String("message", s.message);
  j.Integer("iterations", s.iterations);
  j.Integer("solves", s.solves);
  j.Number("initial_cost", s.initial_cost);
  j.Number("final_cost", s.final_cost);
  j.Integer("observations", s.observations);
  j.Integer("parameter_count", s.parameter_count);
  j.Number("reduced_chi_square", s.reduced_chi_square);
  j.BeginObject("sigma").Bool("estimated", s.sigma_estimated).String("note", s.sigma_note).EndObject();

  WriteParameters(s, j);
  WriteCovariance(s, j);
  WriteStatistics(s, j);

  j.BeginArray("flights");
  for (const FitFlight& f : spec.flights) {
    j.BeginObject();
    j.String("name", f.name).String("problem", f.problem_file).String("measurements", f.measurements_file);
    j.Integer("observations", static_cast<long long>(f.measurements.CountObservations()));
    j.EndObject();
  }
  j.EndArray();
  j.Integer("simulations", s.simulations);
  j.Integer("failed_evaluations", s.failed_evaluations);
  j.Number("wall_time_s", s.wall_time_s);
  j.EndObject();
  return j.str();
}

std::string FormatResidualsCsv(const FitSpec& spec, const FitSummary& s) {
  std::string text = "flight,column,time_s,measured,fitted,residual,sigma,normalized,sigma_source\n";
  for (const ObservationResidual& r : s.residuals) {
    text += spec.flights[static_cast<std::size_t>(r.flight)].name + "," + r.column + "," +
            FormatNumber(r.time_s) + "," + FormatNumber(r.measured) + "," + FormatNumber(r.fitted) +
            "," + FormatNumber(r.residual) + "," + FormatNumber(r.sigma) + "," +
            FormatNumber(r.residual / r.sigma) + "," + (r.sigma_estimated ? "estimated" : "given") + "\n";
  }
  return text;
}

void AddFitFiles(const FitSpec& spec, const FitSummary& summary, OutputSet* out) {
  out->Add("fit.json", FormatFitJson(spec, summary));
  out->Add("fit.resolved.toml", FormatResolvedFit(spec));
  if (summary.termination == "FAILURE") return;
  out->Add("residuals.csv", FormatResidualsCsv(spec, summary));
  for (std::size_t f = 0; f < spec.flights.size(); ++f) {
    const std::string dir = "flights/" + spec.flights[f].name + "/";
    const ProblemSpec& fitted = summary.fitted_problems[f];
    out->Add(dir + "fitted.toml", FormatResolvedProblem(fitted));
    const RunResult run = RunProblem(fitted);
    out->Add(dir + "trajectory.csv", FormatTrajectoryCsv(run.scenario.model, run.result));
  }
}

}  // namespace sixdof
