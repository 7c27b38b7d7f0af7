// The driver's observer (simulation/observer.h): regular samples at exact times, every N
// steps, requested times merged in time order, and no duplicate sample at the final time.

#include "simulation/observer.h"

#include <gtest/gtest.h>

#include <vector>

namespace sixdof {
namespace {

using Samples = std::vector<TrajectorySample<double>>;

/// The state y(t) = (t, 2t, 0, ...): linear, so a cubic Hermite reproduces it exactly.
StateVector<double> Linear(double t) {
  StateVector<double> y = StateVector<double>::Zero();
  y(0) = t;
  y(1) = 2.0 * t;
  return y;
}

DenseSegment<double, kStateSize> Segment(double t0, double t1) {
  StateVector<double> f = StateVector<double>::Zero();
  f(0) = 1.0;
  f(1) = 2.0;
  DenseSegment<double, kStateSize> seg;
  seg.SetHermite(t0, t1 - t0, Linear(t0), f, Linear(t1), f);
  return seg;
}

/// Steps over [0, t_end] at the given ends, as the driver calls the observer.
Samples Observe(const OutputOptions& output, const std::vector<double>& ends) {
  Samples samples;
  Observer<double> observer(output, 0.0, &samples);
  observer.Start(0.0, Linear(0.0), 0.1, ends.empty() ? 0.0 : ends.back());
  double t0 = 0.0;
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const double t1 = ends[k];
    const bool final = k + 1 == ends.size();
    observer.Emit(Segment(t0, t1), t1, Linear(t1), t1 - t0);
    observer.AfterStep(static_cast<long>(k + 1), final, t1, Linear(t1), t1 - t0);
    if (final) observer.AtFinalTime(t1, Linear(t1), t1 - t0);
    t0 = t1;
  }
  return samples;
}

std::vector<double> Times(const Samples& samples) {
  std::vector<double> times;
  for (const auto& s : samples) times.push_back(s.time_s);
  return times;
}

TEST(ObserverTest, RegularSamplesAtExactTimesFromTheDenseOutput) {
  OutputOptions output;
  output.every_s = 0.1;
  const Samples s = Observe(output, {0.33, 0.61, 0.7});
  // 0.7 is the final time and a sample time: one sample there, no duplicate.
  EXPECT_EQ(Times(s), (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}));
  for (const auto& sample : s) EXPECT_DOUBLE_EQ(sample.state(1), 2.0 * sample.time_s);
  EXPECT_EQ(s[4].step_s, 0.61 - 0.33);  // the step in use
}

TEST(ObserverTest, TheFinalTimeOffTheGridGetsItsOwnSample) {
  OutputOptions output;
  output.every_s = 0.25;
  EXPECT_EQ(Times(Observe(output, {0.4, 0.6})), (std::vector<double>{0.0, 0.25, 0.5, 0.6}));
}

TEST(ObserverTest, EveryNStepsSamplesTheStepEndsAndTheFinalStep) {
  OutputOptions output;
  output.every_s = 0.0;
  output.every_steps = 2;
  const Samples s = Observe(output, {0.1, 0.25, 0.3, 0.42, 0.5});
  EXPECT_EQ(Times(s), (std::vector<double>{0.0, 0.25, 0.42, 0.5}));
  // The final step is sampled by AfterStep itself (also where it is not the N-th).
  Samples samples;
  Observer<double> observer(output, 0.0, &samples);
  observer.AfterStep(3, /*final=*/false, 0.3, Linear(0.3), 0.1);
  EXPECT_TRUE(samples.empty());
  observer.AfterStep(3, /*final=*/true, 0.3, Linear(0.3), 0.1);
  EXPECT_EQ(Times(samples), (std::vector<double>{0.3}));
}

TEST(ObserverTest, RequestedTimesAreMergedInTimeOrderWithTheRegularOnes) {
  OutputOptions output;
  output.every_s = 0.2;
  // 0.0 is covered by the initial sample; 0.9 lies after the end and is dropped.
  output.times_s = {0.0, 0.05, 0.31, 0.333, 0.4, 0.59, 0.9};
  const Samples s = Observe(output, {0.3, 0.5, 0.6});
  // A requested time equal to a regular one (0.4) is a sample of its own, after it.
  EXPECT_EQ(Times(s), (std::vector<double>{0.0, 0.05, 0.2, 0.31, 0.333, 0.4, 0.4, 0.59, 0.6}));
  for (const auto& sample : s) EXPECT_DOUBLE_EQ(sample.state(0), sample.time_s);
}

TEST(ObserverTest, StartReservesRoomForTheSamplesAskedFor) {
  OutputOptions output;
  output.every_s = 0.1;
  output.times_s = {0.05, 0.15};
  Samples samples;
  Observer<double> observer(output, 0.0, &samples);
  observer.Start(0.0, Linear(0.0), 0.1, 1.0);
  EXPECT_GE(samples.capacity(), 14u);  // 10 regular, 2 requested, the initial and the final
  Samples long_run;
  Observer<double> capped(output, 0.0, &long_run);
  capped.Start(0.0, Linear(0.0), 0.1, 1e12);  // ended by an event long before, perhaps
  EXPECT_EQ(long_run.capacity(), Observer<double>::kReservedSamples);
}

TEST(ObserverTest, AnEventEndExcludesItsOwnTime) {
  OutputOptions output;
  output.every_s = 0.1;
  Samples samples;
  Observer<double> observer(output, 0.0, &samples);
  observer.Start(0.0, Linear(0.0), 0.1, 0.35);
  observer.Emit(Segment(0.0, 0.35), 0.3, Linear(0.3), 0.35, /*include_stop=*/false);
  EXPECT_EQ(Times(samples), (std::vector<double>{0.0, 0.1, 0.2}));
}

TEST(ObserverTest, SampleTimesOfUnitFractionsAreExactQuotients) {
  OutputOptions output;
  output.every_s = 0.1;
  Samples samples;
  const Observer<double> observer(output, 0.0, &samples);
  EXPECT_EQ(observer.SampleOffset(7), 0.7);  // 7 / 10, where 7 * 0.1 = 0.7000000000000001
  output.every_s = 0.3;
  EXPECT_EQ(observer.SampleOffset(3), 3 * 0.3);
}

}  // namespace
}  // namespace sixdof
