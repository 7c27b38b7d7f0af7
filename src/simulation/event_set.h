#pragma once
// The events of a run, evaluated once per committed step by the driver:
//   terminal events  end the run where g goes from > 0 to <= 0 (simulation/events.h: TERM's
//                    h = h_t and alpha_bar = alpha_bar_t, the atmosphere model's range); how
//                    they are located and the run ended is the termination policy's
//                    (simulation/brent_termination.h, simulation/secant_termination.h);
//   switching events change the flight phase (simulation/right_hand_side.h) where g changes
//                    sign, and the run goes on: the step is cut at the crossing (Brent on the
//                    dense output, which continues the old phase's dynamics smoothly, 1e-12 s),
//                    the event's action sets the phase for the new side of g and the stepper
//                    restarts there, so results do not depend on where the steps fall. Today:
//                    the force-free altitude A_H (report option c: no aerodynamic loads above
//                    it), both ways. A new kind of switch is one more entry of
//                    MakeSwitchingEvents with its action.
// The earliest event of a step wins: the earliest switching crossing cuts the step, and
// terminal events are located in the step up to that cut.

#include <functional>
#include <string>
#include <vector>

#include "sixdof/simulation/scenario.h"
#include "simulation/events.h"
#include "simulation/right_hand_side.h"
#include "simulation/step_view.h"
#include "simulation/terminal_hit.h"

namespace sixdof {

/// Sets the phase for the side of g the state is on (g_positive: g > 0).
using SwitchAction = std::function<void(bool g_positive, FlightPhase* phase)>;

struct SwitchingEvent {
  EventFunction g;
  SwitchAction action;
  bool g_positive = false;  ///< the side of g the current phase belongs to
  std::string name;         ///< recorded in SimulationResult::events when not empty
  /// Fires once, from g > 0 to g <= 0 only: a rise through zero just changes its side
  /// without cutting the step (apogee: the vertical speed rises from 0 on the launcher).
  bool once = false;
  bool fired = false;
  /// A once-event below zero is armed when g rises above this (apogee: 1e-6 m/s, so that the
  /// round-off of a vehicle held on its launcher, ~1e-17 m/s, does not arm it).
  double arm_above = 0.0;
  /// A time event whose time t_s(p) carries derivatives (a Jet run's ignition, burnout or
  /// separation): dt_s/dp, for the saltation of the right-hand side's jump; empty otherwise.
  std::vector<double> time_derivative;
};

/// A terminal event and its g at the start and the end of the current step.
struct TerminalEventState {
  TerminalEvent event;
  double g_start = 0.0;
  double g_end = 0.0;
};

/// The model's switching events: the force-free altitude when aero.force_free_above_m is set;
/// a powered vehicle's ignitions, burnouts and apogee, the rail exit of a launcher, and each
/// stage separation (each once; an ignition or burnout changes no phase: it cuts the step
/// where the thrust has a kink; a separation changes the phase's stage).
template <typename T>
std::vector<SwitchingEvent> MakeSwitchingEvents(const Model<T>& model);

template <typename T>
class EventSet {
 public:
  EventSet(const Model<T>& model, const std::vector<TerminalEvent>& terminal,
           std::vector<SwitchingEvent> switching);
  /// The scenario's terminal events (MakeTerminalEvents) and switching events.
  explicit EventSet(const Scenario<T>& scenario);

  /// At the initial point: g of every event; each switching event sets the phase for its
  /// side. True when there is a switching event (the derivative must be evaluated again).
  bool Start(double t, const StateVector<T>& y, FlightPhase* phase);

  /// The earliest switching event whose g changed side within the step (a crossing located at
  /// the step's end itself is left to the next step, which then begins on the boundary): its
  /// index and *t_switch in [step.t0, step.t1), or -1.
  int LocateSwitch(const StepView<T>& step, double* t_switch) const;

  /// Switching event `index` fires: its side flips and its action sets the phase.
  void Switch(int index, FlightPhase* phase);
  /// Its event function.
  const EventFunction& SwitchFunction(int index) const {
    return switching_[static_cast<std::size_t>(index)].g;
  }
  /// Its dt_s/dp (SwitchingEvent::time_derivative).
  const std::vector<double>& SwitchTimeDerivative(int index) const {
    return switching_[static_cast<std::size_t>(index)].time_derivative;
  }
  /// Its name ("" for the force-free altitude, which is not recorded).
  const std::string& SwitchName(int index) const {
    return switching_[static_cast<std::size_t>(index)].name;
  }

  /// The step ends at (t, y) (before t1 when cut): g of the terminal events there becomes
  /// their g_end, and the previous end their g_start. The termination policy reads both.
  void EndStep(double t, const StateVector<T>& y);

  /// The earliest terminal event of the step (ties: the first): locate(event, &hit) returns
  /// true when the event ends the run in the step and sets hit.t (and hit.iterate).
  template <typename Locate>
  TerminalHit EarliestTerminal(Locate&& locate) const {
    TerminalHit earliest;
    for (std::size_t i = 0; i < terminal_.size(); ++i) {
      TerminalHit hit{static_cast<int>(i), 0.0, false, terminal_[i].g_start};
      if (locate(terminal_[i], &hit) && (earliest.index < 0 || hit.t < earliest.t)) earliest = hit;
    }
    return earliest;
  }

  const std::vector<TerminalEventState>& terminal() const { return terminal_; }
  const Model<T>& model() const { return model_; }
  /// Value part of g(t, y).
  double Evaluate(const EventFunction& g, double t, const StateVector<T>& y) const;

 private:
  const Model<T>& model_;
  std::vector<TerminalEventState> terminal_;
  std::vector<SwitchingEvent> switching_;
};

}  // namespace sixdof
