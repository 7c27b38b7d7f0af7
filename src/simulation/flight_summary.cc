#include "sixdof/simulation/flight_summary.h"

#include <limits>

namespace sixdof {

SamplePeak FindSamplePeak(const std::vector<OutputRow<double>>& rows, int column) {
  SamplePeak peak{-std::numeric_limits<double>::infinity(), rows.front()[kColTime]};
  for (const OutputRow<double>& row : rows) {
    if (row[column] > peak.value) peak = {row[column], row[kColTime]};
  }
  return peak;
}

FlightSummary SummarizeFlight(const std::vector<OutputRow<double>>& rows) {
  FlightSummary s;
  std::size_t top = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][kColAltitude] > rows[top][kColAltitude]) top = i;
  }
  s.apogee = rows[top];
  s.impact = rows.back();
  s.flight_time_s = rows.back()[kColTime] - rows.front()[kColTime];
  s.max_mach = FindSamplePeak(rows, kColMach);
  s.max_dynamic_pressure_pa = FindSamplePeak(rows, kColDynamicPressure);
  s.peak_total_aoa_deg = FindSamplePeak(rows, kColTotalAoa);
  return s;
}

}  // namespace sixdof
