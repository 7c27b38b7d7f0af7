#pragma once
// FNOL-3's termination policy (TERM, Table 5, and FNOL-3 labels 71-82): after every committed
// step each terminal event g (h - h_t while descending, alpha_bar_t - alpha_bar while
// increasing, the atmosphere's limits; simulation/events.h) is evaluated. |g| <= tol while
// moving toward the threshold ends the run at that step (label 73); a sign change starts the
// iterations: up to four plain Runge-Kutta steps from the step's end, each of H F / (FC - F)
// with F, FC the last two values of g and H the last step (labels 78-82, backwards after an
// overshoot), stopping when |g| <= tol. tol is the listing's 1e-5 in its units: 1e-5 ft
// (times fnol3_length_unit_m; 1e-5 m in SI runs) for altitudes, 1e-5 deg for alpha_bar. The
// listing itself stops at the first step past t_t or alpha_bar_t; here the last step is
// shortened to t_t and alpha_bar_t is iterated like h_t. The event time then gets a Newton
// correction in the derivative parts only, so Jet derivatives of the terminal state are
// those of the exact crossing.
//
// TERM tests gamma_E (Y(218)) <= 0 for "descending", but Y(218) is refreshed only by OUT on
// print steps; the falling-altitude event (g from > 0 to <= 0) is the intent and is used. The
// OCR's "IF(Y(8))" in TERM is KY(8) (Y(8) is a setup matrix element). FNOL-3 calls OUT after
// every step (M = 1) and OUT prints every KY(9)-th call: the observer samples every
// output.every_steps committed steps (restarts are not steps; the iterations add the last
// point only, as labels 82 -> 37 skip OUTPUT until 124).

#include "sixdof/simulation/scenario.h"
#include "simulation/event_set.h"
#include "simulation/fnol3_listing_stepper.h"
#include "simulation/run_context.h"
#include "simulation/step_view.h"
#include "simulation/terminal_hit.h"

namespace sixdof {

/// Where the iterations end: the point and its derivative, the segment ending there (for the
/// samples before it) and the last step.
template <typename T>
struct SecantEnd {
  double t;
  StateVector<T> y, f;
  DenseSegment<T, kStateSize> segment;
  double h;
};

template <typename T>
class SecantTermination {
 public:
  explicit SecantTermination(const IntegratorOptions& options)
      : length_unit_m_(options.fnol3_length_unit_m) {}

  /// Labels 73-77; the earliest event first, by a linear estimate of its crossing.
  TerminalHit Detect(const EventSet<T>& events, const StepView<T>& step, double t_stop) const;

  /// Labels 78-82 from (t_stop, y_stop), then the Newton correction and the last samples.
  void Finish(const TerminalHit& hit, const StepView<T>& step, double t_stop,
              const StateVector<T>& y_stop, Fnol3ListingStepper<T>& stepper,
              const EventSet<T>& events, RunContext<T>& run) const;

  /// The listing's convergence test |F| <= 1e-5 (label 73) in its units.
  double Tolerance(const EventFunction& g) const;

 private:
  /// Labels 78-82 from *end (the crossing step's end); false when the state became
  /// non-finite (the run has ended).
  bool Iterate(const TerminalHit& hit, const TerminalEvent& event, double t_stop,
               const StepView<T>& step, Fnol3ListingStepper<T>& stepper,
               const EventSet<T>& events, RunContext<T>& run, SecantEnd<T>* end) const;

  double length_unit_m_;
};

}  // namespace sixdof
