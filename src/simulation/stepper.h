#pragma once
// What the driver (simulation/driver.h) needs of a stepper. A stepper owns its method and
// its step-size control (DOPRI5's controller, a fixed step, FNOL-3's ENE band logic) and
// works on value parts only when it decides steps, so double and Jet take the same steps:
//   Start(t0, y0, f0, t_end)   the initial point and the first step
//   Advance(t_end)             one attempt: kCommitted (pieces() steps, the last one ending
//                              exactly at t_end when final), kRejected (the stepper tries
//                              again), kFailed (failure(); the state is t(), y(), h())
//   piece(i)                   committed step i with its dense output (simulation/step_view.h)
//   Continue()                 the committed steps ran to their end (DOPRI5 grows its step)
//   Restart(t, y, f)           go on from (t, y) with f = f(t, y) after a switching event cut
//                              the step there (the phase changed; the step size is kept)
// Today: Dopri5Stepper, Rk4Stepper (simulation/one_step_stepper.h) and Fnol3ListingStepper
// (simulation/fnol3_listing_stepper.h).

#include <concepts>

#include "sixdof/dynamics/state.h"
#include "simulation/step_view.h"

namespace sixdof {

template <typename S, typename T>
concept Stepper = requires(S s, const S& c, double t, const StateVector<T>& y, int i) {
  s.Start(t, y, y, t);
  { s.Advance(t) } -> std::same_as<StepKind>;
  { c.pieces() } -> std::convertible_to<int>;
  { s.piece(i) } -> std::same_as<StepView<T>>;
  s.Continue();
  s.Restart(t, y, y);
  { c.t() } -> std::convertible_to<double>;
  { c.y() } -> std::convertible_to<const StateVector<T>&>;
  { c.h() } -> std::convertible_to<double>;
  { c.failure() } -> std::convertible_to<const StepFailure&>;
};

}  // namespace sixdof
