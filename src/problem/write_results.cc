#include "sixdof/problem/write_results.h"

#include <fstream>
#include <stdexcept>

#include "sixdof/analysis/resonance_report.h"
#include "sixdof/core/format_number.h"
#include "sixdof/core/json_writer.h"
#include "sixdof/simulation/output_row.h"

namespace sixdof {

std::string FormatTrajectoryCsv(const Model<double>& model, const SimulationResult<double>& result) {
  std::string text;
  const auto& names = OutputColumnNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ',';
    text += names[i];
  }
  text += '\n';
  for (const TrajectorySample<double>& sample : result.samples) {
    const OutputRow<double> row = CalcOutputRow(model, sample);
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) text += ',';
      text += FormatNumber(row[i]);
    }
    text += '\n';
  }
  return text;
}

std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result, double wall_time_s,
                              const ResonanceReport* resonance) {
  JsonWriter j;
  j.BeginObject();
  j.BeginObject("program").String("name", "sixdof").String("version", SIXDOF_VERSION).EndObject();
  j.String("problem", spec.problem.name);
  j.String("status", ToString(result.status));
  j.String("termination_reason", ToString(result.reason));
  j.String("message", result.message);
  const OutputRow<double> last = CalcOutputRow(scenario.model, result.final_sample());
  j.Number("termination_time_s", last[kColTime]);

  j.BeginObject("final_state");
  const auto& names = OutputColumnNames();
  for (int c : {kColTime, kColAltitude, kColLatitude, kColLongitude, kColVelocityNorth,
                kColVelocityEast, kColVelocityDown, kColSpeedEarth, kColAirspeed, kColMach,
                kColFlightPathAngle, kColAzimuth, kColTotalAoa, kColRoll, kColPitch, kColYaw, kColP,
                kColQ, kColR}) {
    j.Number(names[static_cast<std::size_t>(c)], last[c]);
  }
  j.EndObject();

  // Peak over the output samples.
  double peak = -1.0, peak_time = 0.0;
  for (const TrajectorySample<double>& sample : result.samples) {
    const double aoa = CalcOutputRow(scenario.model, sample)[kColTotalAoa];
    if (aoa > peak) {
      peak = aoa;
      peak_time = sample.time_s;
    }
  }
  j.BeginObject("peak_total_aoa")
      .Number("value_deg", peak)
      .Number("time_s", peak_time)
      .String("over", "output samples")
      .EndObject();
  if (resonance != nullptr) WriteResonanceJson(*resonance, &j);

  const IntegratorStats& st = result.stats;
  j.BeginObject("integrator")
      .String("method", scenario.integrator.method == IntegratorMethod::kRk4      ? "rk4"
                        : scenario.integrator.method == IntegratorMethod::kFnol3  ? "fnol3"
                        : scenario.integrator.method == IntegratorMethod::kDop853 ? "dop853"
                                                                                  : "dopri5")
      .Number("relative_tolerance", scenario.integrator.relative_tolerance)
      .Number("absolute_tolerance", scenario.integrator.absolute_tolerance)
      .Integer("steps", st.steps)
      .Integer("rejected_steps", st.rejected_steps)
      .Integer("rhs_evaluations", st.rhs_evaluations)
      .Number("min_step_s", st.min_step_s)
      .Number("max_step_s", st.max_step_s)
      .EndObject();
  j.Integer("samples", static_cast<long long>(result.samples.size()));
  j.Number("wall_time_s", wall_time_s);
  j.EndObject();
  return j.str();
}

}  // namespace sixdof
