#pragma once
// The figures that summarize one flight (summary.json of `sixdof run`, its printed line):
// apogee, terminal point, flight time and peaks, taken over the output samples (double), so
// that each equals a row of trajectory.csv: a peak between two samples is missed by at most
// the output resolution ([output] every_s).

#include <vector>

#include "sixdof/simulation/output_row.h"

namespace sixdof {

/// The largest value of a column over the samples and the time of its first occurrence.
struct SamplePeak {
  double value = 0.0;
  double time_s = 0.0;
};

struct FlightSummary {
  OutputRow<double> apogee;  ///< the sample of greatest altitude_m (the first of equals)
  OutputRow<double> impact;  ///< the terminal point: the last sample (the ground impact when
                             ///< the flight ends at the termination altitude)
  double flight_time_s = 0.0;  ///< last sample's time - first sample's time
  SamplePeak max_mach;
  SamplePeak max_dynamic_pressure_pa;
  SamplePeak peak_total_aoa_deg;
};

/// The peak of `column` over `rows` (at least one row).
SamplePeak FindSamplePeak(const std::vector<OutputRow<double>>& rows, int column);

/// The summary of a flight from its rows (CalcOutputRows; at least one row).
FlightSummary SummarizeFlight(const std::vector<OutputRow<double>>& rows);

}  // namespace sixdof
