// Measurement files: unequal sampling, missing values, sigma columns; and every kind of bad
// file named with line, column, value and expectation. Synthetic measurements: the noise is
// deterministic and standard normal; columns with different spacing share rows.

#include <gtest/gtest.h>

#include <cmath>

#include "sixdof/core/error.h"
#include "sixdof/identification/measurements.h"
#include "sixdof/identification/synthetic.h"
#include "unit/identification/fit_test_support.h"

namespace sixdof::testing {
namespace {

std::string IssuesOf(const std::string& text) {
  try {
    ParseMeasurements(text, "m.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Measurements, UnequalSamplingMissingValuesAndSigmaColumns) {
  const MeasurementSet m = ParseMeasurements(
      "# a comment\n\ntime_s, aoa_deg ,p_radps,aoa_deg_sigma\n0.0,1.5,,0.1\n0.013,NA,2.0,\n"
      "0.05,-0.25,3,0.2\n",
      "m.csv");
  ASSERT_EQ(m.time_s, (std::vector<double>{0.0, 0.013, 0.05}));
  EXPECT_EQ(m.lines, (std::vector<int>{4, 5, 6}));
  ASSERT_EQ(m.columns.size(), 2u);
  const MeasuredColumn& aoa = *m.Find("aoa_deg");
  EXPECT_EQ(aoa.values[0], 1.5);
  EXPECT_TRUE(std::isnan(aoa.values[1]));
  EXPECT_EQ(aoa.values[2], -0.25);
  ASSERT_EQ(aoa.sigma.size(), 3u);
  EXPECT_EQ(aoa.sigma[0], 0.1);
  EXPECT_TRUE(std::isnan(aoa.sigma[1]));
  const MeasuredColumn& p = *m.Find("p_radps");
  EXPECT_TRUE(p.sigma.empty());
  EXPECT_TRUE(std::isnan(p.values[0]));
  EXPECT_EQ(m.CountObservations(), 4u);
  // Written and read back: the same set.
  const MeasurementSet again = ParseMeasurements(FormatMeasurementsCsv(m, {"x"}), "again.csv");
  EXPECT_EQ(again.time_s, m.time_s);
  EXPECT_EQ(again.Find("aoa_deg")->values[2], -0.25);
  EXPECT_EQ(again.Find("aoa_deg")->sigma[2], 0.2);
}

TEST(Measurements, BadFilesAreNamedPrecisely) {
  std::string e = IssuesOf("time_s,aoa_degs\n0,1\n");
  EXPECT_NE(e.find("m.csv:1: column 2 (aoa_degs) = aoa_degs"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean aoa_deg?"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg\n0,1\n0.1,2\n0.1,3\n");
  EXPECT_NE(e.find("m.csv:4: column 1 (time_s) = 0.1: expected strictly increasing times: "
                   "greater than 0.1 on line 3"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg\n0,nan\n");
  EXPECT_NE(e.find("m.csv:2: column 2 (aoa_deg) = nan: expected a finite number, or an empty "
                   "cell or NA for a missing value"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg\n0,1,2\n");
  EXPECT_NE(e.find("m.csv:2: row = 0,1,2: expected 2 comma-separated cells"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg,aoa_deg_sigma\n0,1,-0.1\n");
  EXPECT_NE(e.find("expected a standard deviation > 0"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg,p_radps_sigma\n0,1,0.1\n");
  EXPECT_NE(e.find("no column p_radps"), std::string::npos) << e;
  e = IssuesOf("aoa_deg\n1\n");
  EXPECT_NE(e.find("expected a time_s column"), std::string::npos) << e;
  e = IssuesOf("time_s,step_s\n0,1\n");
  EXPECT_NE(e.find("column 2 (step_s)"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg,aoa_deg\n0,1,1\n");
  EXPECT_NE(e.find("each column once"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg\n,1\n");
  EXPECT_NE(e.find("time is never missing"), std::string::npos) << e;
  e = IssuesOf("time_s,aoa_deg\n0,\n");
  EXPECT_NE(e.find("at least one row with a measured value"), std::string::npos) << e;
  EXPECT_NE(IssuesOf("").find("a header line"), std::string::npos);
}

TEST(Measurements, GaussianNoiseIsDeterministicAndStandardNormal) {
  GaussianNoise a(42), b(42), c(43);
  for (int i = 0; i < 10; ++i) {
    const double x = a.Next();
    EXPECT_EQ(x, b.Next());
    EXPECT_NE(x, c.Next());
  }
  GaussianNoise g(7);
  constexpr int kN = 200000;
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int within = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = g.Next();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    within += std::abs(x) <= 1.0 ? 1 : 0;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.01);
  EXPECT_NEAR(sum4 / kN, 3.0, 0.05);
  EXPECT_NEAR(static_cast<double>(within) / kN, 0.6827, 0.003);
}

TEST(Measurements, SyntheticColumnsWithDifferentSpacingShareRows) {
  SyntheticOptions o;
  o.columns = {"altitude_m", "aoa_deg"};
  o.sigma = {0.0};
  o.every_s = {0.01, 0.004};
  o.start_s = 0.0;
  o.end_s = 0.02;
  const MeasurementSet m = SampleMeasurements(CheapShot(), o);
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 0.004, 0.008, 0.01, 0.012, 0.016, 0.02}));
  // sigma 0: the simulated values (the launch height back from Earth-fixed coordinates, to the
  // ~1e-9 m round-off of a position 6.4e6 m from the centre)
  EXPECT_NEAR(m.columns[0].values[0], 1.5, 1e-8);
  EXPECT_TRUE(std::isnan(m.columns[0].values[1]));
  EXPECT_FALSE(std::isnan(m.columns[0].values[3]));
  EXPECT_TRUE(std::isnan(m.columns[1].values[3]));
  EXPECT_EQ(m.CountObservations(), 3u + 6u);
  o.columns = {"aoa_degree"};
  try {
    SampleMeasurements(CheapShot(), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--columns = aoa_degree"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sixdof::testing
