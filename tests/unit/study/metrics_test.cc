// Trajectory metrics of the optimizer: the spline peak against closed forms, the softmax's
// bounds and smoothness, window and reductions on a simulated flight, and Jet derivatives of
// the metrics against central differences on a fixed-step flight.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "study/hermite_peaks.h"
#include "support/input_policy.h"
#include "sixdof/core/scalar.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/study/metrics.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"
#include "support/reference.h"

namespace sixdof {
namespace {

MetricSpec Metric(const std::string& name) {
  std::string expected;
  const auto m = ParseMetricName(name, &expected);
  EXPECT_TRUE(m.has_value()) << expected;
  return *m;
}

/// The finner of problem (a), shortened.
ProblemSpec Finner(double final_time_s) {
  return LoadProblem(testing::SourceDir() / "problems/optimize/finner_resonance/problem.toml",
                     {"termination.time_s=" + std::to_string(final_time_s)});
}

TEST(MetricsTest, SplinePeakOfSampledCosineIsExact) {
  // y = cos(w (t - t0)) sampled every 1 ms, peak between samples: the spline's maximum is
  // within O(h^3) of 1 and at t0.
  const double w = 117.0, t0 = 0.01234;
  std::vector<double> t, y;
  for (int i = 0; i <= 60; ++i) {
    t.push_back(1e-3 * i);
    y.push_back(std::cos(w * (t.back() - t0)));
  }
  const PeakLocation p = FindPeak(t, y);
  EXPECT_NEAR(p.value, 1.0, 2e-5);
  EXPECT_NEAR(p.time_s, t0, 2e-5);
}

TEST(MetricsTest, NamesAndErrors) {
  EXPECT_EQ(Metric("peak_total_aoa_deg").reduce, MetricReduce::kMax);
  EXPECT_EQ(Metric("max:mach").signal, "mach");
  EXPECT_EQ(Metric("integral_square:q_radps").reduce, MetricReduce::kIntegralSquare);
  std::string expected;
  EXPECT_FALSE(ParseMetricName("peak_aoa", &expected).has_value());
  EXPECT_NE(expected.find("peak_total_aoa_deg"), std::string::npos);
  EXPECT_FALSE(ParseMetricName("max:no_such_column", &expected).has_value());
}

TEST(MetricsTest, ReductionsOnAFlight) {
  const ProblemSpec spec = Finner(0.5);
  const Scenario<double> s = BuildScenario<double>(spec);
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok());
  std::vector<MetricSpec> m = {Metric("final_spin_radps"), Metric("flight_time_s"),
                               Metric("peak_total_aoa_deg"), Metric("integral_total_aoa_squared"),
                               Metric("initial:total_aoa_deg"), Metric("range_m"),
                               Metric("downrange_m"), Metric("crossrange_m")};
  m[2].start_time_s = 0.1;
  m[2].end_time_s = 0.3;
  const std::vector<double> v = EvaluateMetrics(m, s.model, r);
  const std::vector<double> aoa = SignalSeries("total_aoa_deg", s.model, r);
  const std::vector<double> time = SignalSeries("time_s", s.model, r);
  EXPECT_DOUBLE_EQ(v[0], CalcOutputRow(s.model, r.final_sample())[kColP]);
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  double sampled = 0.0, integral = 0.0;
  for (std::size_t i = 0; i < aoa.size(); ++i) {
    if (time[i] >= 0.1 - 1e-12 && time[i] <= 0.3 + 1e-12) sampled = std::max(sampled, aoa[i]);
    if (i > 0) integral += 0.5 * (aoa[i] * aoa[i] + aoa[i - 1] * aoa[i - 1]) * (time[i] - time[i - 1]);
  }
  EXPECT_GE(v[2], sampled);                 // the spline's peak is at or above the samples'
  EXPECT_LE(v[2], sampled * (1.0 + 1e-3));  // and close to them at 1 ms sampling
  EXPECT_NEAR(v[3], integral, 1e-12 * integral);
  EXPECT_NEAR(v[4], 0.1, 1e-9);
  // Launch azimuth 90 deg: the flight goes east, so range ~ downrange and little crossrange.
  EXPECT_GT(v[5], 300.0);
  EXPECT_NEAR(v[6], v[5], 1e-3 * v[5]);
  EXPECT_LT(std::abs(v[7]), 0.01 * v[5]);
}

TEST(MetricsTest, SoftmaxIsAboveTheMaxAndCloseToIt) {
  const ProblemSpec spec = Finner(1.0);
  const Scenario<double> s = BuildScenario<double>(spec);
  const SimulationResult<double> r = Simulate(s);
  std::vector<MetricSpec> m = {Metric("peak_total_aoa_deg"), Metric("peak_total_aoa_deg"),
                               Metric("peak_total_aoa_deg")};
  m[1].smoothing = PeakSmoothing::kSoftmax;
  m[2].smoothing = PeakSmoothing::kPNorm;
  const std::vector<double> v = EvaluateMetrics(m, s.model, r);
  EXPECT_GE(v[1], v[0]);
  // w = c P with P ~ max N^(1/16); the bias is a few w: ~1 % with the default c = 0.003.
  EXPECT_LE(v[1], v[0] * 1.015);
  std::printf("peak %.6f deg, softmax %.6f (+%.2f %%), 16-norm mean %.6f\n", v[0], v[1],
              100.0 * (v[1] / v[0] - 1.0), v[2]);
  EXPECT_LT(v[2], v[0]);  // the p-norm is a mean
}

TEST(MetricsTest, JetDerivativesOfEveryKindOfMetricMatchCentralDifferences) {
  // Fixed-step RK4 (problem (a)'s integrator): AD differentiates the same discrete map as the
  // central differences do. The metrics ride as constraints of a design problem, whose
  // CheckGradient takes five-point differences at steps 1e-2 ... 1e-7 of each scale.
  const std::string text =
      "[optimization]\nproblem = \"" +
      (testing::SourceDir() / "problems/optimize/finner_resonance/problem.toml").string() +
      "\"\n[[variables]]\npath = \"aero.fin_cant_deg\"\nlower = 0.5\nupper = 2.5\n"
      "[[variables]]\npath = \"initial.speed_earth_mps\"\nlower = 600.0\nupper = 1000.0\n"
      "[[objective]]\nmetric = \"peak_total_aoa_deg\"\n";
  std::string constraints;
  for (const char* metric : {"resonance_amplification", "integral_total_aoa_squared", "range_m",
                             "steady_spin_radps", "max:p_radps", "min:total_aoa_deg", "mean:mach",
                             "final:altitude_m"}) {
    constraints += std::string("[[constraints]]\nmetric = \"") + metric + "\"\nupper = 1e9\nstart_time_s = 0.05\n";
  }
  const testing::AllowOutsidePaths absolute_problem_path;
  DesignProblem problem(ParseOptimization(text + constraints, "inline.toml", {"termination.time_s=0.6"}));
  const std::vector<GradientCheckRow> rows = problem.CheckGradient(problem.InitialPoint());
  ASSERT_FALSE(rows.empty());
  // Per function, 1e-6 relative to its gradient in scaled variables (components that are
  // orders of magnitude below the others are compared against the gradient's size).
  const std::vector<double> scale = problem.Scales();
  std::map<std::string, double> norm;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    norm[rows[k].function] = std::max(norm[rows[k].function], std::abs(rows[k].fd) * scale[k % 2]);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const GradientCheckRow& r = rows[k];
    const double floor = 1e-6 * norm[r.function] / scale[k % 2];
    const double magnitude = std::max(std::abs(r.ad), std::abs(r.fd));
    EXPECT_LE(std::abs(r.ad - r.fd), std::max({1e-6 * magnitude, 2.0 * r.uncertainty, floor}))
        << r.function << " / " << r.variable << ": AD " << r.ad << " FD " << r.fd;
    EXPECT_LE(r.uncertainty, 1e-4 * magnitude + 100.0 * floor) << r.function << " / " << r.variable;
  }
}

}  // namespace
}  // namespace sixdof
