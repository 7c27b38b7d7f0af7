#pragma once
// A termination policy's finding in one committed step (simulation/brent_termination.h,
// simulation/secant_termination.h). A policy provides
//   TerminalHit Detect(const EventSet<T>&, const StepView<T>& step, double t_stop)
//       the earliest terminal event that ends the run in [step.t0, t_stop] (t_stop < t1
//       when a switching event cut the step), from each event's g at the step's start and at
//       t_stop (EventSet::EndStep);
//   void Finish(const TerminalHit&, const StepView<T>& step, double t_stop,
//               const StateVector<T>& y_stop, Stepper&, const EventSet<T>&, RunContext<T>&)
//       the samples up to the event and the final one, status and reason.

namespace sixdof {

struct TerminalHit {
  int index = -1;        ///< into EventSet::terminal(); -1: none
  double t = 0.0;        ///< the event time (Brent), or its linear estimate (secant)
  bool iterate = false;  ///< secant: a sign change, the iterations follow (labels 74-82)
  double g_start = 0.0;  ///< g at the step's start
};

}  // namespace sixdof
