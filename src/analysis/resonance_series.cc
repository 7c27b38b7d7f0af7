#include "sixdof/analysis/resonance_series.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "sixdof/analysis/linear_aero.h"
#include "sixdof/analysis/linear_theory.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/flight_condition.h"

namespace sixdof {
namespace {

/// Fixed-plane (alpha, beta) in rad of the body axis x_B relative to the air velocity; see the
/// header. Falls back to the integration-frame angles when the air velocity is vertical.
std::array<double, 2> FixedPlaneAngles(const FlightCondition<double>& fc) {
  const Vec3<double> x_body = fc.R_IB.col(0);
  const Vec3<double> v_air = fc.R_IB * fc.aero.v_air_B;
  const Vec3<double> down = (fc.R_IE * fc.R_EN).col(2);
  const double speed = v_air.norm();
  if (speed == 0.0) return {0.0, 0.0};
  const Vec3<double> e1 = v_air / speed;
  Vec3<double> e2 = down.cross(e1);  // horizontal, to the right of the air velocity
  if (e2.norm() < 1e-9) return {fc.aero.alpha_rad, fc.aero.beta_rad};
  e2.normalize();
  const Vec3<double> e3 = e1.cross(e2);  // in the vertical plane, downward
  const double c1 = x_body.dot(e1), c2 = x_body.dot(e2), c3 = x_body.dot(e3);
  return {std::atan2(-c3, c1), std::atan2(-c2, c1)};
}

}  // namespace

const std::array<std::string_view, kNumResonanceColumns>& ResonanceColumnNames() {
  static const std::array<std::string_view, kNumResonanceColumns> names = {
      "time_s", "altitude_m", "mach", "airspeed_mps", "density_kgpm3", "spin_radps",
      "total_aoa_deg", "aoa_fixed_plane_deg", "sideslip_fixed_plane_deg",
      "gyroscopic_p_pcal", "static_m_pcal2", "damping_h_pcal", "magnus_t_pcal",
      "fast_frequency_radpcal", "slow_frequency_radpcal", "fast_damping_pcal",
      "slow_damping_pcal", "fast_frequency_radps", "slow_frequency_radps", "fast_damping_ps",
      "slow_damping_ps", "pitch_frequency_radps", "resonant_spin_radps", "spin_ratio",
      "gyroscopic_stability", "dynamic_stability", "effective_damping_ratio",
      "trim_amplification", "trim_phase_lag_deg", "trim_angle_deg", "steady_spin_radps"};
  return names;
}

ResonanceRow CalcResonanceRow(const Model<double>& vehicle,
                              const TrajectorySample<double>& sample) {
  const Model<double>& model = vehicle.Stage(sample.stage);  // the flying stage's
  const double deg = units::kRadToDeg;
  const FlightCondition<double> fc =
      CalcFlightCondition(model, sample.time_s, sample.state, ConditionDetail::kFull);
  // A powered vehicle: the instantaneous mass properties, and the static moment about the
  // moving CG.
  const LinearAeroCoefficients<double> aero = CalcLinearAeroAtCg(model, fc.aero.mach, sample.time_s);
  const MassProperties<double> mass = MassPropertiesAt(model, sample.time_s);
  const double spin = sample.state(state_index::kRates);
  const LinearTheory<double> th = CalcLinearTheory(
      aero, mass, LinearTheoryCondition<double>{fc.air.density_kgpm3, fc.aero.airspeed_mps, spin});
  const double per_s = th.calibers_per_s;
  const std::array<double, 2> fixed_plane = FixedPlaneAngles(fc);

  ResonanceRow row;
  row[kResTime] = sample.time_s;
  row[kResAltitude] = fc.geodetic.altitude_m;
  row[kResMach] = fc.aero.mach;
  row[kResAirspeed] = fc.aero.airspeed_mps;
  row[kResDensity] = fc.air.density_kgpm3;
  row[kResSpin] = spin;
  row[kResTotalAoa] = fc.aero.total_aoa_rad * deg;
  row[kResAoaFixedPlane] = fixed_plane[0] * deg;
  row[kResSideslipFixedPlane] = fixed_plane[1] * deg;
  row[kResGyroscopicP] = th.gyroscopic_p_pcal;
  row[kResStaticM] = th.static_m_pcal2;
  row[kResDampingH] = th.damping_h_pcal;
  row[kResMagnusT] = th.magnus_t_pcal;
  row[kResFastFrequencyPcal] = th.fast_frequency_radpcal;
  row[kResSlowFrequencyPcal] = th.slow_frequency_radpcal;
  row[kResFastDampingPcal] = th.fast_damping_pcal;
  row[kResSlowDampingPcal] = th.slow_damping_pcal;
  row[kResFastFrequency] = th.fast_frequency_radpcal * per_s;
  row[kResSlowFrequency] = th.slow_frequency_radpcal * per_s;
  row[kResFastDamping] = th.fast_damping_pcal * per_s;
  row[kResSlowDamping] = th.slow_damping_pcal * per_s;
  row[kResPitchFrequency] = th.natural_frequency_radpcal * per_s;
  row[kResResonantSpin] = th.resonant_spin_radpcal * per_s;
  row[kResSpinRatio] = th.spin_ratio;
  row[kResGyroscopicStability] = th.gyroscopic_stability;
  row[kResDynamicStability] = th.dynamic_stability;
  row[kResEffectiveDampingRatio] = th.effective_damping_ratio;
  row[kResTrimAmplification] = th.trim_amplification;
  row[kResTrimPhaseLag] = th.trim_phase_lag_rad * deg;
  row[kResTrimAngle] = aero.trim_angle_rad * deg;
  row[kResSteadySpin] = th.steady_spin_radpcal * per_s;
  return row;
}

std::vector<ResonanceRow> CalcResonanceSeries(const Model<double>& model,
                                              const SimulationResult<double>& result) {
  std::vector<ResonanceRow> rows;
  rows.reserve(result.samples.size());
  for (const TrajectorySample<double>& sample : result.samples)
    rows.push_back(CalcResonanceRow(model, sample));
  return rows;
}

std::string FormatResonanceCsv(const std::vector<ResonanceRow>& rows) {
  std::string text;
  const auto& names = ResonanceColumnNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ',';
    text += names[i];
  }
  text += '\n';
  for (const ResonanceRow& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) text += ',';
      text += FormatNumber(row[i]);
    }
    text += '\n';
  }
  return text;
}

namespace {

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view cell = line.substr(start, comma == std::string_view::npos ? comma : comma - start);
    while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\r')) cell.remove_prefix(1);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.remove_suffix(1);
    cells.push_back(cell);
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

bool ParseCell(std::string_view cell, double* value) {
  if (cell == "nan" || cell == "-nan") {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (cell == "inf" || cell == "-inf") {
    *value = cell[0] == '-' ? -std::numeric_limits<double>::infinity()
                            : std::numeric_limits<double>::infinity();
    return true;
  }
  const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), *value);
  return result.ec == std::errc() && result.ptr == cell.data() + cell.size() && !cell.empty();
}

}  // namespace

std::vector<ResonanceRow> ParseResonanceCsv(std::string_view text, const std::string& source_name) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  if (lines.empty() || lines[0].empty())
    throw InputError(InputIssue{source_name, "", 1, "", "a header line of resonance.csv columns"});
  const std::vector<std::string_view> header = SplitCells(lines[0]);
  std::array<std::size_t, kNumResonanceColumns> index{};
  const auto& names = ResonanceColumnNames();
  std::vector<InputIssue> issues;
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::size_t found = header.size();
    for (std::size_t h = 0; h < header.size(); ++h)
      if (header[h] == names[c]) found = h;
    if (found == header.size())
      issues.push_back({source_name, std::string(names[c]), 1, "",
                        "a column of that name (resonance.csv written by sixdof run --resonance)"});
    index[c] = found;
  }
  if (!issues.empty()) throw InputError(issues);
  std::vector<ResonanceRow> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].empty() || lines[l] == "\r") continue;
    const std::vector<std::string_view> cells = SplitCells(lines[l]);
    const int line = static_cast<int>(l + 1);
    if (cells.size() != header.size())
      throw InputError(InputIssue{source_name, "", line, std::to_string(cells.size()) + " cells",
                                  std::to_string(header.size()) + " cells, as in the header"});
    ResonanceRow row;
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (!ParseCell(cells[index[c]], &row[c]))
        throw InputError(InputIssue{source_name, std::string(names[c]), line,
                                    std::string(cells[index[c]]), "a number"});
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sixdof
