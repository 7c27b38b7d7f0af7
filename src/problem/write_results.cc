#include "sixdof/problem/write_results.h"

#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "sixdof/analysis/resonance_report.h"
#include "sixdof/core/format_number.h"
#include "sixdof/core/json_writer.h"
#include "sixdof/core/provenance.h"
#include "sixdof/simulation/flight_summary.h"
#include "sixdof/simulation/launch_frame.h"
#include "sixdof/simulation/output_row.h"

namespace sixdof {

std::string FormatTrajectoryCsv(const Model<double>& model, const SimulationResult<double>& result,
                                std::span<const int> columns) {
  return FormatTrajectoryCsv(model, CalcOutputRows(model, result), columns);
}

std::string FormatTrajectoryCsv(const Model<double>& model, const std::vector<OutputRow<double>>& rows,
                                std::span<const int> columns) {
  std::vector<int> all;
  if (columns.empty()) {
    const int count = model.staged()    ? kNumOutputColumns
                      : model.powered() ? kNumSingleStageOutputColumns
                                        : kNumUnpoweredOutputColumns;
    for (int c = 0; c < count; ++c) all.push_back(c);
    columns = all;
  }
  std::string text;
  const auto& names = OutputColumnNames();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) text += ',';
    text += names[static_cast<std::size_t>(columns[i])];
  }
  text += '\n';
  text.reserve(text.size() + rows.size() * columns.size() * 24);  // a number and its comma
  for (const OutputRow<double>& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) text += ',';
      AppendNumber(row[static_cast<std::size_t>(columns[i])], &text);
    }
    text += '\n';
  }
  return text;
}

namespace {

/// `columns` of `row` under their trajectory.csv names.
void WriteColumns(const OutputRow<double>& row, std::initializer_list<int> columns, JsonWriter* j) {
  const auto& names = OutputColumnNames();
  for (int c : columns) j->Number(names[static_cast<std::size_t>(c)], row[c]);
}

/// Apogee, terminal point, flight time and the peaks of Mach number and dynamic pressure.
void WriteFlightFigures(const FlightSummary& f, JsonWriter* j) {
  j->Number("flight_time_s", f.flight_time_s);
  j->BeginObject("apogee");
  WriteColumns(f.apogee, {kColTime, kColAltitude, kColDownrange}, j);
  j->EndObject();
  j->BeginObject("impact");
  WriteColumns(f.impact, {kColTime, kColLatitude, kColLongitude, kColLaunchNorth, kColLaunchEast,
                          kColDownrange, kColCrossrange, kColGroundRange}, j);
  j->Number("speed_mps", f.impact[kColSpeedEarth]);
  j->Number("flight_path_angle_deg", f.impact[kColFlightPathAngle]);
  j->EndObject();
  j->BeginObject("max_mach").Number("value", f.max_mach.value).Number("time_s", f.max_mach.time_s).EndObject();
  j->BeginObject("max_dynamic_pressure_pa")
      .Number("value", f.max_dynamic_pressure_pa.value)
      .Number("time_s", f.max_dynamic_pressure_pa.time_s)
      .EndObject();
}

/// The event's flight condition under the columns' names.
void WriteEventFigures(const OutputRow<double>& row, JsonWriter* j) {
  WriteColumns(row, {kColTime, kColAltitude, kColLaunchUp, kColDownrange, kColSpeedEarth,
                     kColAirspeed, kColMach, kColFlightPathAngle, kColTotalAoa, kColP,
                     kColMass, kColThrust}, j);
}

/// A powered flight's events (ignition, burnout, rail exit, apogee) in time order, and the
/// rail exit and the last burnout on their own.
void WriteEvents(const Model<double>& model, const SimulationResult<double>& result,
                 JsonWriter* j) {
  const LaunchPoint<double> launch = CalcLaunchPoint(model, result);
  std::vector<OutputRow<double>> rows;
  for (const EventRecord<double>& e : result.events) {
    rows.push_back(
        CalcOutputRow(model, TrajectorySample<double>{e.time_s, e.state, 0.0, e.stage}, launch));
  }
  j->BeginArray("events");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    j->BeginObject().String("name", result.events[i].name);
    WriteEventFigures(rows[i], j);
    j->EndObject();
  }
  j->EndArray();
  int rail_exit = -1, burnout = -1;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (result.events[i].name == "rail_exit") rail_exit = static_cast<int>(i);
    if (result.events[i].name.starts_with("burnout")) burnout = static_cast<int>(i);
  }
  if (rail_exit >= 0) {
    j->BeginObject("rail_exit");
    WriteEventFigures(rows[static_cast<std::size_t>(rail_exit)], j);
    j->EndObject();
  }
  if (burnout >= 0) {
    j->BeginObject("burnout");
    WriteEventFigures(rows[static_cast<std::size_t>(burnout)], j);
    j->EndObject();
  }
}

}  // namespace

std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result, double wall_time_s,
                              const ResonanceReport* resonance) {
  return FormatSummaryJson(spec, scenario, result, CalcOutputRows(scenario.model, result),
                           wall_time_s, resonance);
}

std::string FormatSummaryJson(const ProblemSpec& spec, const Scenario<double>& scenario,
                              const SimulationResult<double>& result,
                              const std::vector<OutputRow<double>>& rows, double wall_time_s,
                              const ResonanceReport* resonance) {
  const FlightSummary flight = SummarizeFlight(rows);
  JsonWriter j;
  j.BeginObject();
  j.BeginObject("program").String("name", "sixdof").String("version", SIXDOF_VERSION).EndObject();
  WriteProvenance(j);
  j.String("problem", spec.problem.name);
  j.String("status", ToString(result.status));
  j.String("termination_reason", ToString(result.reason));
  j.String("message", result.message);
  const OutputRow<double>& last = flight.impact;
  j.Number("termination_time_s", last[kColTime]);

  j.BeginObject("final_state");
  WriteColumns(last, {kColTime, kColAltitude, kColLatitude, kColLongitude, kColVelocityNorth,
                      kColVelocityEast, kColVelocityDown, kColSpeedEarth, kColAirspeed, kColMach,
                      kColFlightPathAngle, kColAzimuth, kColTotalAoa, kColRoll, kColPitch, kColYaw,
                      kColP, kColQ, kColR}, &j);
  j.EndObject();

  // Peak over the output samples.
  j.BeginObject("peak_total_aoa")
      .Number("value_deg", flight.peak_total_aoa_deg.value)
      .Number("time_s", flight.peak_total_aoa_deg.time_s)
      .String("over", "output samples")
      .EndObject();
  WriteFlightFigures(flight, &j);
  if (!result.events.empty()) WriteEvents(scenario.model, result, &j);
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
