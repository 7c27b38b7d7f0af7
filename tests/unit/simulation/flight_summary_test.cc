// The flight's figures of summary.json (simulation/flight_summary.h) on hand-made rows.

#include "sixdof/simulation/flight_summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sixdof {
namespace {

/// Rows of a parabola h = 100 t - 5 t^2 sampled every 1 s from 0 to 20 s, flying north at
/// 50 m/s; Mach and dynamic pressure peak at launch and at the end, equal there.
std::vector<OutputRow<double>> Parabola() {
  std::vector<OutputRow<double>> rows;
  for (int k = 0; k <= 20; ++k) {
    OutputRow<double> r{};
    const double t = k;
    r[kColTime] = t;
    r[kColAltitude] = 100.0 * t - 5.0 * t * t;
    r[kColLaunchNorth] = r[kColDownrange] = 50.0 * t;
    r[kColMach] = std::hypot(50.0, 100.0 - 10.0 * t) / 340.0;
    r[kColDynamicPressure] = 100.0 * r[kColMach];
    r[kColTotalAoa] = k == 7 || k == 9 ? 2.0 : 1.0;
    rows.push_back(r);
  }
  return rows;
}

TEST(FlightSummaryTest, ApogeeImpactAndPeaksAreRowsOfTheTrajectory) {
  const FlightSummary s = SummarizeFlight(Parabola());
  EXPECT_EQ(s.apogee[kColTime], 10.0);
  EXPECT_EQ(s.apogee[kColAltitude], 500.0);
  EXPECT_EQ(s.apogee[kColDownrange], 500.0);
  EXPECT_EQ(s.impact[kColTime], 20.0);
  EXPECT_EQ(s.impact[kColAltitude], 0.0);
  EXPECT_EQ(s.impact[kColLaunchNorth], 1000.0);
  EXPECT_EQ(s.flight_time_s, 20.0);
  // Equal maxima at t = 0 and t = 20: the first is reported (as the peak total angle of
  // attack always was).
  EXPECT_EQ(s.max_mach.time_s, 0.0);
  EXPECT_DOUBLE_EQ(s.max_mach.value, std::hypot(50.0, 100.0) / 340.0);
  EXPECT_EQ(s.max_dynamic_pressure_pa.time_s, 0.0);
  EXPECT_EQ(s.peak_total_aoa_deg.value, 2.0);
  EXPECT_EQ(s.peak_total_aoa_deg.time_s, 7.0);
}

TEST(FlightSummaryTest, ADescentFromTheStartHasItsApogeeAtLaunch) {
  std::vector<OutputRow<double>> rows = Parabola();
  rows.erase(rows.begin(), rows.begin() + 12);  // from t = 12 s, descending
  const FlightSummary s = SummarizeFlight(rows);
  EXPECT_EQ(s.apogee[kColTime], 12.0);
  EXPECT_EQ(s.flight_time_s, 8.0);
}

}  // namespace
}  // namespace sixdof
