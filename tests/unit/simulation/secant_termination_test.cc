// FNOL-3's termination policy (simulation/secant_termination.h): the listing's label 73 ends
// the run at a step within tol of h_t, a sign change starts the secant iterations (labels
// 78-82), and the tolerance is 1e-5 in the listing's units.

#include "simulation/secant_termination.h"

#include <gtest/gtest.h>

#include "sixdof/dynamics/initial_state.h"
#include "sixdof/simulation/output_row.h"
#include "simulation/brent_termination.h"

namespace sixdof {
namespace {

/// Straight down at 10 m/s from 100 m with no forces: h(t) = 100 - 10 t.
Model<double> FreeFall(StateVector<double>* y0) {
  Model<double> model;
  model.earth = EarthModel::Sphere(6371000.0, 3.986e14, 0.0);
  model.earth.gravity = GravityModel::kNone;
  model.atmosphere.kind = AtmosphereKind::kConstant;
  model.mass = {10.0, Vec3<double>(0.1, 1.0, 1.0)};
  const GeodeticInitialConditions<double> ic{
      {0.0, 0.0, 100.0}, Vec3<double>(0, 0, 10.0), 0.0, 0.0, 0.0, Vec3<double>::Zero(), false};
  *y0 = CalcGeodeticInitialState(model, ic, 0.0);
  return model;
}

/// One FNOL-3 step of 0.3 s (constant step, plain Runge-Kutta) towards h_t, then the policy.
IntegratorOptions Fnol3ConstantStep(double length_unit_m) {
  IntegratorOptions o;
  o.method = IntegratorMethod::kFnol3;
  o.fnol3_mode = 1;
  o.fnol3_ene = 0.0;
  o.fixed_step_s = 0.3;
  o.fnol3_length_unit_m = length_unit_m;
  return o;
}

struct Fixture {
  explicit Fixture(double h_t, double length_unit_m = 1.0)
      : model(FreeFall(&y0)), options(Fnol3ConstantStep(length_unit_m)) {
    output.every_s = 0.1;
    const TerminalEvent event{{EventQuantity::kAltitude, h_t, true},
                              SimulationStatus::kCompleted, TerminationReason::kAltitude};
    events = std::make_unique<EventSet<double>>(model, std::vector<TerminalEvent>{event},
                                                std::vector<SwitchingEvent>{});
    events->Start(0.0, y0, &rhs.phase);
    stepper.Start(0.0, y0, rhs(0.0, y0), 10.0);
    observer.Start(0.0, y0, stepper.h(), 10.0);
    EXPECT_EQ(stepper.Advance(10.0), StepKind::kCommitted);
    step = stepper.piece(0);
    events->EndStep(step.t1, *step.y1);
  }
  double Altitude(const TrajectorySample<double>& s) const {
    return CalcOutputRow(model, s)[kColAltitude];
  }

  StateVector<double> y0;
  Model<double> model;
  IntegratorOptions options;
  OutputOptions output;
  SimulationResult<double> result;
  RightHandSide<double> rhs{model, &result.stats.rhs_evaluations};
  Observer<double> observer{output, 0.0, &result.samples};
  Fnol3ListingStepper<double> stepper{options, rhs};
  std::unique_ptr<EventSet<double>> events;
  StepView<double> step;
};

TEST(SecantTerminationTest, ASignChangeIsIteratedBackToTheThreshold) {
  Fixture f(97.5);  // crossed at 0.25 s; the step ends at 0.3 s, 97 m
  const SecantTermination<double> secant(f.options);
  const TerminalHit hit = secant.Detect(*f.events, f.step, f.step.t1);
  ASSERT_EQ(hit.index, 0);
  EXPECT_TRUE(hit.iterate);
  EXPECT_NEAR(hit.t, 0.25, 1e-9);  // the linear estimate, for ordering
  RunContext<double> run{f.model, f.rhs, f.observer, f.result};
  secant.Finish(hit, f.step, f.step.t1, *f.step.y1, f.stepper, *f.events, run);
  EXPECT_EQ(f.result.reason, TerminationReason::kAltitude);
  // One secant step, H F / (FC - F) = 0.3 (-0.5) / 3 = -0.05 s: backwards onto h_t.
  EXPECT_EQ(f.result.stats.steps, 1);
  EXPECT_NEAR(f.result.stats.max_step_s, 0.05, 1e-9);
  EXPECT_NEAR(f.result.final_sample().time_s, 0.25, 1e-9);
  EXPECT_NEAR(f.Altitude(f.result.final_sample()), 97.5, 1e-5);
  // Samples before the end at the regular times, none after it.
  ASSERT_EQ(f.result.samples.size(), 4u);
  EXPECT_EQ(f.result.samples[2].time_s, 0.2);
}

TEST(SecantTerminationTest, WithinTolOfTheThresholdEndsTheRunAtTheStepLabel73) {
  Fixture f(97.0 - 5e-6);  // not crossed: g = +5e-6 m at the step's end, falling
  const SecantTermination<double> secant(f.options);
  const TerminalHit hit = secant.Detect(*f.events, f.step, f.step.t1);
  ASSERT_EQ(hit.index, 0);
  EXPECT_FALSE(hit.iterate);
  EXPECT_EQ(hit.t, f.step.t1);
  // Brent needs the sign change.
  EXPECT_LT(BrentTermination<double>(f.options).Detect(*f.events, f.step, f.step.t1).index, 0);
  RunContext<double> run{f.model, f.rhs, f.observer, f.result};
  secant.Finish(hit, f.step, f.step.t1, *f.step.y1, f.stepper, *f.events, run);
  EXPECT_EQ(f.result.stats.steps, 0);  // no iteration
  EXPECT_NEAR(f.result.final_sample().time_s, 0.3, 1e-12);
}

TEST(SecantTerminationTest, TheToleranceIsInTheListingsUnits) {
  Fixture feet(97.0 - 5e-6, 0.3048);  // 1e-5 ft = 3.05e-6 m < 5e-6 m: not yet
  const SecantTermination<double> secant(feet.options);
  EXPECT_NEAR(secant.Tolerance({EventQuantity::kAltitude, 0.0, true}), 3.048e-6, 1e-18);
  EXPECT_NEAR(secant.Tolerance({EventQuantity::kTotalAoa, 0.0, false}), 1.745329e-7, 1e-12);
  EXPECT_LT(secant.Detect(*feet.events, feet.step, feet.step.t1).index, 0);
}

}  // namespace
}  // namespace sixdof
