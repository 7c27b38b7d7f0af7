// The study layer: the evaluator against a direct simulation of the same problem, its AD
// gradient against central differences, its statuses, batch = serial and threads = serial
// bit for bit, and the executors' ordering and exception rules.

#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/simulation/simulate.h"
#include "sixdof/study/evaluator.h"
#include "support/reference.h"

namespace sixdof {
namespace {

/// The demo coast (constant coefficients), shortened so that a case takes milliseconds.
ProblemSpec Coast() {
  return LoadProblem(testing::SourceDir() / "problems/demo/finner_coast.toml",
                     {"termination.time_s=1.5", "output.every_s=0.01"});
}

ParameterSpace Space() {
  return ParameterSpace(std::vector<StudyParameter>{{"aero.drag_coefficient", {"aero.drag_coefficient"}, 0.0, 2.0, 1.0},
                         {"initial.pitch_deg", {"initial.pitch_deg"}, -90.0, 90.0, 10.0}});
}

std::vector<MetricSpec> Metrics() {
  std::string expected;
  return {*ParseMetricName("peak_total_aoa_deg", &expected), *ParseMetricName("final:altitude_m", &expected),
          *ParseMetricName("max:mach", &expected)};
}

Evaluator MakeEvaluator() {
  EvaluationRequest request;
  request.metrics = Metrics();
  return Evaluator(Coast(), Space(), request);
}

bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(Evaluator, AgreesWithADirectSimulation) {
  const Evaluator evaluator = MakeEvaluator();
  const std::vector<double> x = {0.35, 4.0};
  const PointResult point = evaluator.Evaluate(x, false);
  ASSERT_TRUE(point.ok()) << point.message;

  ProblemSpec spec = Coast();
  SetScalar(spec, "aero.drag_coefficient", 0.35);
  SetScalar(spec, "initial.pitch_deg", 4.0);
  const Scenario<double> s = BuildScenario<double>(spec);
  const SimulationResult<double> r = Simulate(s);
  const std::vector<double> direct = EvaluateMetrics(Metrics(), s.model, r);
  ASSERT_EQ(point.metrics.size(), direct.size());
  for (std::size_t k = 0; k < direct.size(); ++k) EXPECT_TRUE(SameBits(point.metrics[k], direct[k])) << k;
  EXPECT_EQ(evaluator.double_simulations(), 1);
}

TEST(Evaluator, AdGradientMatchesCentralDifferences) {
  const Evaluator evaluator = MakeEvaluator();
  const std::vector<double> x = {0.35, 4.0};
  const PointResult ad = evaluator.Evaluate(x, true);
  ASSERT_TRUE(ad.ok()) << ad.message;
  ASSERT_TRUE(ad.has_gradient);
  EXPECT_EQ(evaluator.jet_simulations(), 1);  // two parameters: one pass
  const std::vector<double> h = {1e-5, 1e-4};
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<double> up = x, down = x;
    up[i] += h[i];
    down[i] -= h[i];
    const PointResult fu = evaluator.Evaluate(up, false), fd = evaluator.Evaluate(down, false);
    ASSERT_TRUE(fu.ok() && fd.ok());
    for (std::size_t k = 0; k < ad.metrics.size(); ++k) {
      const double central = (fu.metrics[k] - fd.metrics[k]) / (2.0 * h[i]);
      // DOPRI5 at rtol 1e-10: the frozen-step AD derivative misses the step-size adaptation
      // (README, Design "Derivatives"); measured 3.9e-5 (relative, floor 1), allowed 5x that.
      EXPECT_NEAR(ad.gradient[k][i], central, 2e-4 * std::max(1.0, std::abs(central)))
          << "metric " << k << " parameter " << i;
      worst = std::max(worst, std::abs(ad.gradient[k][i] - central) / std::max(1.0, std::abs(central)));
    }
  }
  std::printf("evaluator AD vs central differences: worst %.2e (relative, floor 1)\n", worst);
  // Values of the Jet pass equal the double run to round-off.
  const PointResult plain = evaluator.Evaluate(x, false);
  for (std::size_t k = 0; k < ad.metrics.size(); ++k)
    EXPECT_NEAR(ad.metrics[k], plain.metrics[k], 1e-9 * std::max(1.0, std::abs(plain.metrics[k])));
}

TEST(Evaluator, FailuresAreStatuses) {
  // A negative mass: the problem's validation rejects the point.
  const Evaluator mass(Coast(), ParameterSpace(std::vector<StudyParameter>{{"vehicle.mass_kg", {"vehicle.mass_kg"}}}), {});
  const PointResult invalid = mass.Evaluate(std::vector<double>{-1.0}, false);
  EXPECT_EQ(invalid.status, PointStatus::kInvalidPoint);
  EXPECT_NE(invalid.message.find("vehicle.mass_kg"), std::string::npos) << invalid.message;

  EvaluationRequest guard;
  guard.max_steps = 3;
  const Evaluator short_run(Coast(), Space(), guard);
  const PointResult failed = short_run.Evaluate(std::vector<double>{0.35, 4.0}, false);
  EXPECT_EQ(failed.status, PointStatus::kSimulationFailed);
  EXPECT_EQ(failed.message.rfind("max_steps: ", 0), 0u) << failed.message;

  EvaluationRequest late;
  late.sample_times_s = {0.5, 9.0};  // the flight ends at 1.5 s
  const PointRun<double> missing =
      Evaluator(Coast(), Space(), late).Run<double>(std::vector<double>{0.35, 4.0});
  EXPECT_EQ(missing.status, PointStatus::kMissingSample);
  EXPECT_NE(missing.message.find("before the measurement at t = 9 s"), std::string::npos) << missing.message;

  EvaluationRequest window;
  std::string expected;
  MetricSpec empty = *ParseMetricName("max:mach", &expected);
  empty.start_time_s = 100.0;  // no sample in the window
  window.metrics = {empty};
  const PointResult nan = Evaluator(Coast(), Space(), window).Evaluate(std::vector<double>{0.35, 4.0}, false);
  EXPECT_EQ(nan.status, PointStatus::kNonFiniteMetric);
}

TEST(Evaluator, SampleTimesGiveRowsAtExactlyThoseTimes) {
  EvaluationRequest request;
  request.sample_times_s = {0.0, 0.123, 0.5, 1.25};
  const PointRun<double> run = Evaluator(Coast(), Space(), request).Run<double>(std::vector<double>{0.35, 4.0});
  ASSERT_TRUE(run.ok()) << run.message;
  ASSERT_EQ(run.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(run.rows[i][kColTime], request.sample_times_s[i]);
}

TEST(Evaluator, UnusedParameterIsDetected) {
  const Evaluator evaluator(Coast(), ParameterSpace(std::vector<StudyParameter>{
                                {"aero.fin_cant_deg", {"aero.fin_cant_deg"}},
                                {"aero.drag_coefficient", {"aero.drag_coefficient"}}}),
                            {});
  const std::vector<double> x = {1.0, 0.3};
  EXPECT_FALSE(evaluator.ParameterIsUsed(0, x));  // the constant model has no fin cant
  EXPECT_TRUE(evaluator.ParameterIsUsed(1, x));
}

TEST(Evaluator, BatchOnThreadsEqualsSerialBitForBit) {
  const Evaluator evaluator = MakeEvaluator();
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 8; ++i) points.push_back({0.2 + 0.05 * i, -3.0 + 1.5 * i});
  points.push_back({0.3, 89.0});  // a near-vertical launch
  std::vector<PointResult> serial;
  for (const auto& x : points) serial.push_back(evaluator.Evaluate(x, true));
  const SerialExecutor one;
  const ThreadExecutor two(2), three(3);
  for (const Executor* executor : std::vector<const Executor*>{&one, &two, &three}) {
    const std::vector<PointResult> batch = evaluator.EvaluateBatch(points, true, *executor);
    ASSERT_EQ(batch.size(), serial.size());
    for (std::size_t p = 0; p < points.size(); ++p) {
      EXPECT_EQ(batch[p].status, serial[p].status) << p;
      ASSERT_EQ(batch[p].metrics.size(), serial[p].metrics.size());
      for (std::size_t k = 0; k < serial[p].metrics.size(); ++k) {
        EXPECT_TRUE(SameBits(batch[p].metrics[k], serial[p].metrics[k])) << p << " " << k;
        for (std::size_t i = 0; i < points[p].size(); ++i)
          EXPECT_TRUE(SameBits(batch[p].gradient[k][i], serial[p].gradient[k][i])) << p << " " << k;
      }
    }
  }
}

TEST(Executor, EveryIndexOnceAndTheLowestExceptionWins) {
  for (int threads : {1, 2, 4}) {
    const auto executor = MakeExecutor(threads);
    std::vector<std::atomic<int>> hits(100);
    executor->Run(hits.size(), [&](std::size_t i) { ++hits[i]; });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    const std::vector<int> squares =
        MapIndexed<int>(*executor, 10, [](std::size_t i) { return static_cast<int>(i * i); });
    for (std::size_t i = 0; i < squares.size(); ++i) EXPECT_EQ(squares[i], static_cast<int>(i * i));
    try {
      executor->Run(20, [](std::size_t i) {
        if (i == 7 || i == 13) throw std::runtime_error("task " + std::to_string(i));
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 7");
    }
  }
  EXPECT_THROW(ThreadExecutor(0), std::invalid_argument);
}

}  // namespace
}  // namespace sixdof
