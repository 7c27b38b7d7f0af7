#pragma once
// The scalar event functions of a simulation and the terminal events built from them: the
// report's TERM conditions (altitude while descending, total angle of attack while
// increasing) and the limits of the atmosphere model. A function g(t, y) is signed so that
// its event fires when g goes from > 0 to <= 0; the same functions serve switching events
// (simulation/event_set.h: the force-free altitude A_H, report option c).

#include <vector>

#include "sixdof/dynamics/flight_condition.h"
#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

enum class EventQuantity {
  kAltitude,
  kTotalAoa,
  kTime,            ///< t (a powered vehicle's ignitions and burnouts)
  kLauncherTravel,  ///< the vehicle's travel along its launcher (dynamics/launcher.h)
  kLauncherDrive,   ///< the acceleration the forces would give along the launcher
  kVerticalSpeed,   ///< up component of the velocity relative to the Earth (apogee)
};

/// g(t, y) = +-(quantity - threshold).
struct EventFunction {
  EventQuantity quantity;
  double threshold;
  bool falling;  ///< true: g = quantity - threshold (fires when the quantity decreases through it)
};

/// An event that ends the run, with the status and reason it ends it with.
struct TerminalEvent {
  EventFunction g;
  SimulationStatus status;
  TerminationReason reason;
};

/// The events implied by the termination options and the atmosphere's range.
std::vector<TerminalEvent> MakeTerminalEvents(const TerminationOptions& termination,
                                              const AtmosphereModel& atmosphere);

/// g(t, y) = quantity - threshold, signed so that the event fires when g goes from > 0 to <= 0.
template <typename T>
T EvaluateEvent(const EventFunction& g, const Model<T>& model, double t, const StateVector<T>& y);

}  // namespace sixdof
