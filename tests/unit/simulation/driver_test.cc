// The one driver (simulation/driver.h) with every stepper: a step cut by a switching event
// (the force-free altitude) is a committed step, sampled with output.every_steps like any
// other, and the run restarts at the crossing in the new phase.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "sixdof/dynamics/initial_state.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof {
namespace {

/// Straight up at 100 m/s from 1000 m, no gravity, drag below A_H = 1050 m (reached near 0.5 s).
Scenario<double> Climb(IntegratorMethod method) {
  Scenario<double> s;
  s.model.earth = EarthModel::Sphere(6371000.0, 3.986e14, 0.0);
  s.model.earth.gravity = GravityModel::kNone;
  s.model.atmosphere.kind = AtmosphereKind::kConstant;
  s.model.mass = {10.0, Vec3<double>(0.1, 1.0, 1.0)};
  s.model.aero.constant.reference_area_m2 = 0.01;
  s.model.aero.constant.drag_coefficient = 0.3;
  s.model.aero.force_free_above_m = 1050.0;
  const GeodeticInitialConditions<double> ic{{0.0, 0.0, 1000.0}, Vec3<double>(0, 0, -100.0),
                                             0.0, M_PI / 2.0, 0.0, Vec3<double>::Zero(), false};
  s.initial_state = CalcGeodeticInitialState(s.model, ic, 0.0);
  s.integrator.method = method;
  s.integrator.fixed_step_s = 0.03;  // RK4's step, FNOL-3's G
  s.integrator.relative_tolerance = 1e-10;
  s.integrator.absolute_tolerance = 1e-10;
  s.termination.time_s = 1.0;
  s.output.every_s = 0.0;
  s.output.every_steps = 1;
  return s;
}

TEST(DriverTest, AStepCutByASwitchingEventIsSampledAsAStepWithEveryStepper) {
  for (IntegratorMethod method :
       {IntegratorMethod::kDopri5, IntegratorMethod::kRk4, IntegratorMethod::kFnol3}) {
    const Scenario<double> s = Climb(method);
    const SimulationResult<double> r = Simulate(s);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.reason, TerminationReason::kFinalTime);
    // Every committed step once, and the initial state.
    EXPECT_EQ(static_cast<long>(r.samples.size()), r.stats.steps + 1) << static_cast<int>(method);
    int at_crossing = 0;
    double drag_below = 0.0, force_above = 0.0;
    for (const auto& sample : r.samples) {
      const OutputRow<double> row = CalcOutputRow(s.model, sample);
      if (std::abs(row[kColAltitude] - 1050.0) < 1e-9) ++at_crossing;
      if (row[kColAltitude] < 1049.0) drag_below = std::min(drag_below, row[kColForceBodyX]);
      if (row[kColAltitude] > 1051.0) {
        force_above = std::max(force_above, std::abs(row[kColForceBodyX]));
      }
    }
    EXPECT_EQ(at_crossing, 1) << static_cast<int>(method);  // the cut step's end
    EXPECT_LT(drag_below, 0.0);
    EXPECT_EQ(force_above, 0.0);
    EXPECT_EQ(r.final_sample().time_s, 1.0);
  }
}

}  // namespace
}  // namespace sixdof

namespace sixdof {
namespace {

// IntegratorOptions::progress (the progress line of `sixdof run`): with progress_every_s = 0
// it is called at every clock reading (every 256 steps), with the time and steps so far, and
// the run's result does not depend on it; a run shorter than progress_every_s never calls it.
TEST(DriverTest, TheProgressHookReportsTimeAndStepsWithoutChangingTheRun) {
  Scenario<double> s = Climb(IntegratorMethod::kRk4);
  s.integrator.fixed_step_s = 1e-4;  // 10000 steps
  s.output.every_steps = 100;
  const SimulationResult<double> plain = Simulate(s);
  std::vector<std::pair<double, long>> reports;
  s.integrator.progress = [&](double t_s, long steps) { reports.emplace_back(t_s, steps); };
  s.integrator.progress_every_s = 1e9;
  const SimulationResult<double> quick = Simulate(s);
  ASSERT_TRUE(quick.ok()) << quick.message;
  EXPECT_EQ(quick.stats.steps, plain.stats.steps);
  EXPECT_EQ(quick.final_sample().state, plain.final_sample().state);
  EXPECT_TRUE(reports.empty());
  s.integrator.progress_every_s = 0.0;
  Simulate(s);
  ASSERT_GE(reports.size(), 30u);  // 10000 steps / 256
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GT(reports[i].first, reports[i - 1].first);
    EXPECT_GT(reports[i].second, reports[i - 1].second);
  }
  EXPECT_LE(reports.back().first, 1.0);
  EXPECT_LE(reports.back().second, quick.stats.steps);
}

}  // namespace
}  // namespace sixdof
