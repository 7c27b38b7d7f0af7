#include "simulation/brent_termination.h"

#include <algorithm>
#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/math/root_finding.h"

namespace sixdof {

template <typename T>
TerminalHit BrentTermination<T>::Detect(const EventSet<T>& events, const StepView<T>& step,
                                        double t_stop) const {
  return events.EarliestTerminal([&](const TerminalEventState& e, TerminalHit* hit) {
    if (!(e.g_start > 0.0 && e.g_end <= 0.0)) return false;
    const auto g = [&](double t) { return events.Evaluate(e.event.g, t, step.dense->Evaluate(t)); };
    hit->t = FindBracketedRoot(g, step.t0, t_stop, e.g_start, e.g_end, 1e-12);
    return true;
  });
}

template <typename T>
void BrentTermination<T>::Finish(const TerminalHit& hit, const StepView<T>& step,
                                 const EventSet<T>& events, RunContext<T>& run) const {
  const TerminalEvent& event = events.terminal()[static_cast<std::size_t>(hit.index)].event;
  const DenseSegment<T, kStateSize>& seg = *step.dense;
  const double t_event = hit.t;
  StateVector<T> y = seg.Evaluate(t_event);
  T t = T(t_event);
  // g' by Richardson extrapolation of central differences over +-h/4 and +-h/2 on the
  // interpolant (a polynomial, valid outside the step too): error O(h^4), and the round-off in
  // g (altitude from ~6.4e6 m coordinates: ~1e-9 m) stays near 1e-8 relative. (A central
  // difference over +-1e-6 h left g', and so the derivatives of flight time and impact point,
  // wrong by ~0.5 %.)
  const double dt = 0.25 * std::max(seg.h, 1e-9);
  const auto g_value = [&](double tt) { return events.Evaluate(event.g, tt, seg.Evaluate(tt)); };
  const double d1 = (g_value(t_event + dt) - g_value(t_event - dt)) / (2.0 * dt);
  const double d2 = (g_value(t_event + 2.0 * dt) - g_value(t_event - 2.0 * dt)) / (4.0 * dt);
  const double g_dot = (4.0 * d1 - d2) / 3.0;
  if (g_dot != 0.0 && std::isfinite(g_dot)) {
    const T g = EvaluateEvent(event.g, run.model, t_event, y);
    const T delta = -(g - T(Value(g))) / T(g_dot);  // derivative part only
    y += seg.EvaluateDerivative(t_event) * delta;
    t += delta;
  }
  run.observer.Emit(seg, t_event, y, step.h, /*include_stop=*/false);  // samples before it
  EndAtTerminalEvent(event, t, y, step.h, t_event, run);
}

template class BrentTermination<double>;
template class BrentTermination<Jet>;

}  // namespace sixdof
