// Event location of the driver (simulation/event_set.h, simulation/brent_termination.h) on
// one step's dense output, against closed forms: a terminal event and a switching event
// located to 1e-12 s, the earliest of two events in one step wins, and a switching event
// cuts the step before later terminal events.

#include "simulation/event_set.h"

#include <gtest/gtest.h>

#include <cmath>

#include "simulation/brent_termination.h"

namespace sixdof {
namespace {

constexpr double kRadius = 1000.0;  // a small sphere: altitudes carry ~1e-13 m of round-off

Model<double> SmallSphere() {
  Model<double> model;
  model.earth = EarthModel::Sphere(kRadius, 0.0, 0.0);
  model.earth.gravity = GravityModel::kNone;
  model.atmosphere.kind = AtmosphereKind::kConstant;
  return model;
}

/// Vertical flight h(t) = h0 + v0 t - a t^2 / 2 along the polar axis, and its derivative.
struct Vertical {
  double h0, v0, a;
  StateVector<double> State(double t) const {
    StateVector<double> y = StateVector<double>::Zero();
    y(state_index::kPosition + 2) = kRadius + h0 + v0 * t - 0.5 * a * t * t;
    y(state_index::kVelocity + 2) = v0 - a * t;
    return y;
  }
  StateVector<double> Derivative(double t) const {
    StateVector<double> f = StateVector<double>::Zero();
    f(state_index::kPosition + 2) = v0 - a * t;
    f(state_index::kVelocity + 2) = -a;
    return f;
  }
  /// The earlier time at which h = level.
  double TimeAt(double level) const {
    const double c = h0 - level;
    return v0 > 0.0 ? (v0 - std::sqrt(v0 * v0 + 2.0 * a * c)) / a
                    : (v0 + std::sqrt(v0 * v0 + 2.0 * a * c)) / a;
  }
};

/// The step [0, t1] of the motion: a cubic Hermite, exact for a quadratic.
struct Step {
  Step(const Vertical& m, double t1) : y0(m.State(0.0)), y1(m.State(t1)), f1(m.Derivative(t1)) {
    dense.SetHermite(0.0, t1, y0, m.Derivative(0.0), y1, f1);
    view = {0.0, t1, t1, false, &y0, &y1, &f1, &dense};
  }
  StateVector<double> y0, y1, f1;
  DenseSegment<double, kStateSize> dense;
  StepView<double> view;
};

TerminalEvent Falling(double level) {
  return {{EventQuantity::kAltitude, level, true}, SimulationStatus::kCompleted,
          TerminationReason::kAltitude};
}
TerminalEvent Rising(double level) {
  return {{EventQuantity::kAltitude, level, false}, SimulationStatus::kOutsideAtmosphereModel,
          TerminationReason::kNone};
}

TEST(EventSetTest, TheEarliestTerminalEventOfAStepIsLocatedTo1e12Seconds) {
  const Model<double> model = SmallSphere();
  const Vertical fall{100.0, -20.0, 9.8};  // h = 60 m at 1.4703 s, 50 m at 1.8090 s
  const Step step(fall, 2.0);
  EventSet<double> events(model, {Falling(50.0), Falling(60.0)}, {});
  FlightPhase phase;
  EXPECT_FALSE(events.Start(0.0, step.y0, &phase));  // no switching event
  events.EndStep(step.view.t1, step.y1);
  const BrentTermination<double> brent{IntegratorOptions()};
  const TerminalHit hit = brent.Detect(events, step.view, step.view.t1);
  ASSERT_EQ(hit.index, 1);  // listed second, crossed first
  EXPECT_NEAR(hit.t, fall.TimeAt(60.0), 1e-12);
  EXPECT_EQ(hit.g_start, 40.0);
  // Listed the other way round, the same event wins.
  EventSet<double> swapped(model, {Falling(60.0), Falling(50.0)}, {});
  swapped.Start(0.0, step.y0, &phase);
  swapped.EndStep(step.view.t1, step.y1);
  EXPECT_EQ(brent.Detect(swapped, step.view, step.view.t1).index, 0);
  // A crossing in the wrong direction is no event.
  EventSet<double> rising(model, {Rising(60.0)}, {});
  rising.Start(0.0, step.y0, &phase);
  rising.EndStep(step.view.t1, step.y1);
  EXPECT_LT(brent.Detect(rising, step.view, step.view.t1).index, 0);
}

TEST(EventSetTest, TheForceFreeSwitchIsLocatedTo1e12SecondsAndFlipsThePhase) {
  Model<double> model = SmallSphere();
  model.aero.force_free_above_m = 150.0;
  const Vertical climb{100.0, 50.0, 9.8};  // h = 150 m at 1.1238 s
  const Step step(climb, 2.0);
  EventSet<double> events(model, {}, MakeSwitchingEvents(model));
  FlightPhase phase;
  phase.aero = AeroSwitch::kOff;
  EXPECT_TRUE(events.Start(0.0, step.y0, &phase));
  EXPECT_EQ(phase.aero, AeroSwitch::kOn);  // below A_H at the start
  double t_switch = 0.0;
  ASSERT_EQ(events.LocateSwitch(step.view, &t_switch), 0);
  EXPECT_NEAR(t_switch, climb.TimeAt(150.0), 1e-12);
  events.Switch(0, &phase);
  EXPECT_EQ(phase.aero, AeroSwitch::kOff);
  // Restarted at the crossing in the new phase, a step further up crosses nothing; one
  // back down through A_H switches again.
  const Step above(Vertical{160.0, 10.0, 0.0}, 1.0);
  EXPECT_LT(events.LocateSwitch(above.view, &t_switch), 0);
  const Step down(Vertical{160.0, -20.0, 0.0}, 1.0);  // h = 150 m at 0.5 s
  ASSERT_EQ(events.LocateSwitch(down.view, &t_switch), 0);
  EXPECT_NEAR(t_switch, 0.5, 1e-12);
  events.Switch(0, &phase);
  EXPECT_EQ(phase.aero, AeroSwitch::kOn);
}

TEST(EventSetTest, ASwitchCutsTheStepBeforeLaterTerminalEventsButNotBeforeEarlierOnes) {
  Model<double> model = SmallSphere();
  model.aero.force_free_above_m = 150.0;
  const Vertical climb{100.0, 50.0, 9.8};  // 120 m at 0.417 s, 150 m at 1.124 s, 170 m at 1.675 s
  const Step step(climb, 2.0);
  const BrentTermination<double> brent{IntegratorOptions()};
  FlightPhase phase;
  double t_switch = 0.0;
  {
    EventSet<double> events(model, {Rising(170.0)}, MakeSwitchingEvents(model));
    events.Start(0.0, step.y0, &phase);
    ASSERT_EQ(events.LocateSwitch(step.view, &t_switch), 0);
    events.EndStep(t_switch, step.dense.Evaluate(t_switch));  // as the driver: up to the cut
    EXPECT_LT(brent.Detect(events, step.view, t_switch).index, 0);
  }
  {
    EventSet<double> events(model, {Rising(170.0)}, MakeSwitchingEvents(model));
    events.Start(0.0, step.y0, &phase);
    events.EndStep(step.view.t1, step.y1);  // the whole step: found
    EXPECT_NEAR(brent.Detect(events, step.view, step.view.t1).t, climb.TimeAt(170.0), 1e-12);
  }
  {
    EventSet<double> events(model, {Rising(120.0)}, MakeSwitchingEvents(model));
    events.Start(0.0, step.y0, &phase);
    ASSERT_EQ(events.LocateSwitch(step.view, &t_switch), 0);
    events.EndStep(t_switch, step.dense.Evaluate(t_switch));
    const TerminalHit hit = brent.Detect(events, step.view, t_switch);
    ASSERT_EQ(hit.index, 0);  // before the switch: ends the run
    EXPECT_NEAR(hit.t, climb.TimeAt(120.0), 1e-12);
  }
}

}  // namespace
}  // namespace sixdof
