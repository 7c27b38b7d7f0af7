#pragma once
// What the driver shares with its termination policies: the model, the right-hand side, the
// observer and the result being built, with the bookkeeping both use.

#include <string>

#include "sixdof/simulation/simulation_result.h"
#include "simulation/events.h"
#include "simulation/observer.h"
#include "simulation/right_hand_side.h"

namespace sixdof {

template <typename T>
struct RunContext {
  const Model<T>& model;
  RightHandSide<T>& rhs;
  Observer<T>& observer;
  SimulationResult<T>& result;
};

template <typename T>
bool AllFinite(const StateVector<T>& y);

/// A committed step of h (its magnitude counts: FNOL-3's iterations may step backwards).
void CountStep(double h, IntegratorStats* stats);

/// Ends the run with a numerical failure (the caller adds the last sample).
template <typename T>
void EndWithFailure(SimulationStatus status, const std::string& message,
                    SimulationResult<T>* result);

/// Ends the run at terminal `event` with the final sample (t, y, h); t_value is the event
/// time in messages.
template <typename T>
void EndAtTerminalEvent(const TerminalEvent& event, const T& t, const StateVector<T>& y,
                        double h, double t_value, RunContext<T>& run);

}  // namespace sixdof
