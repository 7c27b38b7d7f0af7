#include "simulation/secant_termination.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/input/value_text.h"

namespace sixdof {

template <typename T>
double SecantTermination<T>::Tolerance(const EventFunction& g) const {
  return g.quantity == EventQuantity::kAltitude ? 1e-5 * length_unit_m_ : 1e-5 * units::kDegToRad;
}

template <typename T>
TerminalHit SecantTermination<T>::Detect(const EventSet<T>& events, const StepView<T>& step,
                                         double t_stop) const {
  return events.EarliestTerminal([&](const TerminalEventState& e, TerminalHit* hit) {
    const double g_old = e.g_start, g_new = e.g_end;
    if (!(g_old > 0.0)) return false;
    const bool near = std::abs(g_new) <= Tolerance(e.event.g) && g_new < g_old;  // label 73
    const bool crossed = g_new <= 0.0;                                           // labels 74-77
    if (!near && !crossed) return false;
    hit->t = near ? t_stop : step.t0 + (t_stop - step.t0) * g_old / (g_old - g_new);
    hit->iterate = !near;
    return true;
  });
}

template <typename T>
bool SecantTermination<T>::Iterate(const TerminalHit& hit, const TerminalEvent& event,
                                   double t_stop, const StepView<T>& step,
                                   Fnol3ListingStepper<T>& stepper, const EventSet<T>& events,
                                   RunContext<T>& run, SecantEnd<T>* end) const {
  double fc = hit.g_start;  // F, FC the last two values of g, H the last step
  double fv = events.Evaluate(event.g, end->t, end->y);
  double big_h = t_stop - step.t0;
  for (int nf = 1; nf <= 4; ++nf) {                                  // 78, 82
    if (fc == fv) break;
    big_h = big_h * fv / (fc - fv);                                  // 81
    const auto q = stepper.IterationStep(end->t, end->y, end->f, big_h);  // 79-80: JA = 4 -> 37
    CountStep(big_h, &run.result.stats);
    if (!AllFinite(q.y1) || !AllFinite(q.f1)) {
      EndWithFailure(SimulationStatus::kNonFiniteState,
                     "state became non-finite in a termination iteration at t = " +
                         FormatDouble(q.t1) + " s", &run.result);
      run.observer.Add(end->t, end->y, end->h);
      return false;
    }
    end->segment.SetHermite(q.t0, q.h, q.y0, q.f0, q.y1, q.f1);
    end->t = q.t1;
    end->y = q.y1;
    end->f = q.f1;
    end->h = big_h;
    fc = fv;                                                         // 71
    fv = events.Evaluate(event.g, end->t, end->y);                   // 72
    if (std::abs(fv) <= Tolerance(event.g)) break;                   // 73 -> 731
  }
  return true;
}

namespace {

/// Newton correction, derivative parts only: t* = t - g / g'. g' = dg/dy f + dg/dt by a
/// central difference along the tangent y + f s, |s| <= dt: second-order terms cancel, and
/// dt = h/10 of the crossing step keeps the difference far above the rounding of g (an
/// altitude computed from ECI coordinates of 6.4e6 m carries ~1e-9 m of it; the last secant
/// step can be much too short for a difference quotient). Returns t*; corrects end->y.
template <typename T>
T CorrectEventTime(const EventFunction& g, double h_crossing, const EventSet<T>& events,
                   const Model<T>& model, SecantEnd<T>* end) {
  const double t = end->t;
  const StateVector<T>& y = end->y;
  const StateVector<T>& f = end->f;
  T t_final = T(t);
  const double dt = 0.1 * std::max(std::abs(h_crossing), 1e-9);
  const auto g_value = [&](double sign) {
    return events.Evaluate(g, t + sign * dt, StateVector<T>(y + f * T(sign * dt)));
  };
  const double g_dot = (g_value(1.0) - g_value(-1.0)) / (2.0 * dt);
  if (g_dot != 0.0 && std::isfinite(g_dot)) {
    const T g_t = EvaluateEvent(g, model, t, y);
    const T delta = -(g_t - T(Value(g_t))) / T(g_dot);
    end->y += f * delta;
    t_final += delta;
  }
  return t_final;
}

}  // namespace

template <typename T>
void SecantTermination<T>::Finish(const TerminalHit& hit, const StepView<T>& step,
                                  double t_stop, const StateVector<T>& y_stop,
                                  Fnol3ListingStepper<T>& stepper, const EventSet<T>& events,
                                  RunContext<T>& run) const {
  const TerminalEvent& event = events.terminal()[static_cast<std::size_t>(hit.index)].event;
  SecantEnd<T> end{t_stop, y_stop,
                   t_stop < step.t1 ? run.rhs(t_stop, y_stop) : *step.f1,  // cut at a switch
                   *step.dense, step.h};
  if (hit.iterate && !Iterate(hit, event, t_stop, step, stepper, events, run, &end)) return;
  const T t_final = CorrectEventTime(event.g, step.h, events, run.model, &end);
  // Regular samples before the end: from the crossing step, then (past it) the last iteration.
  if (end.t > t_stop) {
    run.observer.Emit(*step.dense, t_stop, y_stop, step.h);
    run.observer.Emit(end.segment, end.t, end.y, end.h, /*include_stop=*/false);
  } else {
    run.observer.Emit(*step.dense, end.t, end.y, end.h, /*include_stop=*/false);
  }
  EndAtTerminalEvent(event, t_final, end.y, end.h, end.t, run);
}

template class SecantTermination<double>;
template class SecantTermination<Jet>;

}  // namespace sixdof
