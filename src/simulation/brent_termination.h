#pragma once
// The default termination policy: a terminal event fires where g goes from > 0 to <= 0 within
// a committed step and is located in double on the step's dense output by Brent's method to
// 1e-12 s (far below the 1e-9 s the termination time must be accurate to); the earliest
// event of the step wins. The event time then gets one Newton correction in T, t* = t_d -
// g(t_d) / g'(t_d): its value part is a no-op (g = 0 at the root to round-off), its
// derivative part is -dg/dparameters / g', so derivatives of event-time quantities (impact
// point, flight time) are exact.

#include "sixdof/simulation/scenario.h"
#include "simulation/event_set.h"
#include "simulation/run_context.h"
#include "simulation/step_view.h"
#include "simulation/terminal_hit.h"

namespace sixdof {

template <typename T>
class BrentTermination {
 public:
  explicit BrentTermination(const IntegratorOptions& /*options*/) {}

  /// The earliest terminal event with g_start > 0 >= g_end, located in [step.t0, t_stop].
  TerminalHit Detect(const EventSet<T>& events, const StepView<T>& step, double t_stop) const;

  template <typename Stepper>
  void Finish(const TerminalHit& hit, const StepView<T>& step, double /*t_stop*/,
              const StateVector<T>& /*y_stop*/, Stepper& /*stepper*/, const EventSet<T>& events,
              RunContext<T>& run) const {
    Finish(hit, step, events, run);
  }
  /// The state at the located time from the dense output, corrected; the samples before it.
  void Finish(const TerminalHit& hit, const StepView<T>& step, const EventSet<T>& events,
              RunContext<T>& run) const;
};

}  // namespace sixdof
