#include "simulation/event_set.h"

#include <algorithm>

#include "sixdof/core/scalar.h"
#include "sixdof/math/root_finding.h"
#include "sixdof/vehicle/motor.h"

namespace sixdof {
namespace {

std::vector<double> DerivativeParts(double) { return {}; }
/// Empty when every part is 0 (a time no seed depends on: nothing to correct).
std::vector<double> DerivativeParts(const Jet& x) {
  if (x.v.isZero(0.0)) return {};
  return {x.v.data(), x.v.data() + x.v.size()};
}

}  // namespace

template <typename T>
std::vector<SwitchingEvent> MakeSwitchingEvents(const Model<T>& model) {
  std::vector<SwitchingEvent> events;
  if (model.aero.force_free_above_m) {
    // g = h - A_H; above A_H (g > 0) the aerodynamic loads are off.
    const SwitchAction aero_off_above = [](bool above, FlightPhase* phase) {
      phase->aero = above ? AeroSwitch::kOff : AeroSwitch::kOn;
    };
    events.emplace_back();
    events.back().g = {EventQuantity::kAltitude, *model.aero.force_free_above_m, true};
    events.back().action = aero_off_above;
  }
  const SwitchAction none = [](bool, FlightPhase*) {};
  const auto once = [&](EventFunction g, SwitchAction action, std::string name) {
    SwitchingEvent e;
    e.g = g;
    e.action = std::move(action);
    e.name = std::move(name);
    e.once = true;
    events.push_back(std::move(e));
  };
  // A time event at t_s(p).
  const auto at_time = [&](const T& t_s, SwitchAction action, std::string name) {
    once({EventQuantity::kTime, Value(t_s), false}, std::move(action), std::move(name));
    events.back().time_derivative = DerivativeParts(t_s);
  };
  if (model.launcher.present()) {
    // g = L - travel: on the launcher while g > 0.
    once({EventQuantity::kLauncherTravel, model.launcher.length_m, false},
         [](bool on, FlightPhase* phase) {
           phase->constraint = on ? Constraint::kOnLauncher : Constraint::kFree;
         },
         "rail_exit");
    // g = -drive: held at rest while the forces push the vehicle back (thrust below weight).
    once({EventQuantity::kLauncherDrive, 0.0, false},
         [](bool held, FlightPhase* phase) {
           phase->constraint = held ? Constraint::kHeldOnLauncher : Constraint::kOnLauncher;
         },
         "lift_off");
  }
  for (std::size_t i = 0; i < model.propulsion.motors.size(); ++i) {
    const Motor<T>& motor = model.propulsion.motors[i];
    const std::string n = std::to_string(i + 1);
    at_time(motor.ignition_time_s, none, "ignition_" + n);
    at_time(BurnoutTime(motor), none, "burnout_" + n);
  }
  // Separation j + 1 at its time: stage j + 1 flies after it. (At the start every event sets
  // the side it is on: before a separation at most stage j, after it at least j + 1.)
  for (std::size_t j = 0; j < model.separation_times_s.size(); ++j) {
    const int after = static_cast<int>(j) + 1;
    at_time(model.separation_times_s[j],
            [after](bool before, FlightPhase* phase) {
              phase->stage =
                  before ? std::min(phase->stage, after - 1) : std::max(phase->stage, after);
            },
            "separation_" + std::to_string(after));
  }
  if (model.powered() || model.launcher.present() || model.staged()) {
    once({EventQuantity::kVerticalSpeed, 0.0, true}, none, "apogee");
    events.back().arm_above = 1e-6;  // m/s
  }
  return events;
}

template <typename T>
EventSet<T>::EventSet(const Model<T>& model, const std::vector<TerminalEvent>& terminal,
                      std::vector<SwitchingEvent> switching)
    : model_(model), switching_(std::move(switching)) {
  terminal_.reserve(terminal.size());
  for (const TerminalEvent& e : terminal) terminal_.push_back({e, 0.0});
}

template <typename T>
EventSet<T>::EventSet(const Scenario<T>& s)
    : EventSet(s.model, MakeTerminalEvents(s.termination, s.model.atmosphere),
               MakeSwitchingEvents(s.model)) {}

template <typename T>
double EventSet<T>::Evaluate(const EventFunction& g, double t, const StateVector<T>& y) const {
  return Value(EvaluateEvent(g, model_, t, y));
}

template <typename T>
bool EventSet<T>::Start(double t, const StateVector<T>& y, FlightPhase* phase) {
  for (TerminalEventState& e : terminal_) e.g_end = Evaluate(e.event.g, t, y);
  for (SwitchingEvent& e : switching_) {
    e.g_positive = Evaluate(e.g, t, y) > (e.once ? e.arm_above : 0.0);
    e.action(e.g_positive, phase);
  }
  return !switching_.empty();
}

template <typename T>
int EventSet<T>::LocateSwitch(const StepView<T>& step, double* t_switch) const {
  int first = -1;
  for (std::size_t i = 0; i < switching_.size(); ++i) {
    const SwitchingEvent& e = switching_[i];
    if (e.once && (e.fired || !e.g_positive)) continue;  // EndStep follows its rise
    const double g_new = Evaluate(e.g, step.t1, *step.y1);
    if ((g_new > 0.0) == e.g_positive) continue;  // still on the same side
    const auto g = [&](double t) { return Evaluate(e.g, t, step.dense->Evaluate(t)); };
    const double g_old = g(step.t0);
    const double t_i = (g_old > 0.0) == (g_new > 0.0)
                           ? step.t0  // the step began on the boundary
                           : FindBracketedRoot(g, step.t0, step.t1, g_old, g_new, 1e-12);
    if (t_i < step.t1 && (first < 0 || t_i < *t_switch)) {
      first = static_cast<int>(i);
      *t_switch = t_i;
    }
  }
  return first;
}

template <typename T>
void EventSet<T>::Switch(int index, FlightPhase* phase) {
  SwitchingEvent& e = switching_[static_cast<std::size_t>(index)];
  e.g_positive = !e.g_positive;
  e.action(e.g_positive, phase);
  if (e.once) e.fired = true;
}

template <typename T>
void EventSet<T>::EndStep(double t, const StateVector<T>& y) {
  for (TerminalEventState& e : terminal_) {
    e.g_start = e.g_end;
    e.g_end = Evaluate(e.event.g, t, y);
  }
  for (SwitchingEvent& e : switching_) {
    if (e.once && !e.fired && !e.g_positive) e.g_positive = Evaluate(e.g, t, y) > e.arm_above;
  }
}

template class EventSet<double>;
template class EventSet<Jet>;
template std::vector<SwitchingEvent> MakeSwitchingEvents<double>(const Model<double>&);
template std::vector<SwitchingEvent> MakeSwitchingEvents<Jet>(const Model<Jet>&);

}  // namespace sixdof
