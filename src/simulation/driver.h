#pragma once
// The one simulation driver: integrates from the initial state until a termination
// condition with any stepper (simulation/stepper.h), its events evaluated once per committed
// step (simulation/event_set.h), sampled by the observer (simulation/observer.h), and ended
// at a terminal event by a termination policy (simulation/brent_termination.h, the default;
// simulation/secant_termination.h, FNOL-3's). Simulate<T> (simulation/simulate.cc) picks the
// stepper and the policy of IntegratorOptions::method.
//
// Per committed step: count it; a non-finite state ends the run; the earliest switching
// crossing cuts the step; terminal events are located up to the cut (the earliest ends the
// run); otherwise the step's samples, and at a cut the switch (new phase, f re-evaluated,
// the stepper restarts there), or at t_t the end of the run. max_steps guards the number of
// committed steps (rejections are not steps).

#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

template <typename T, typename StepperT, typename Termination>
SimulationResult<T> RunDriver(const Scenario<T>& scenario);

}  // namespace sixdof
