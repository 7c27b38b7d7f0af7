#include "simulation/run_context.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
bool AllFinite(const StateVector<T>& y) {
  for (int i = 0; i < kStateSize; ++i) {
    if (!std::isfinite(Value(y(i)))) return false;
  }
  return true;
}

void CountStep(double h, IntegratorStats* stats) {
  ++stats->steps;
  const double a = std::abs(h);
  stats->min_step_s = stats->steps == 1 ? a : std::min(stats->min_step_s, a);
  stats->max_step_s = std::max(stats->max_step_s, a);
}

template <typename T>
void EndWithFailure(SimulationStatus status, const std::string& message,
                    SimulationResult<T>* result) {
  result->status = status;
  result->reason = TerminationReason::kNone;
  result->message = message;
}

template <typename T>
void EndAtTerminalEvent(const TerminalEvent& event, const T& t, const StateVector<T>& y,
                        double h, double t_value, RunContext<T>& run) {
  run.observer.AddAtEvent(t, y, h);
  run.result.status = event.status;
  run.result.reason = event.reason;
  if (event.status == SimulationStatus::kOutsideAtmosphereModel) {
    std::ostringstream msg;
    msg << "altitude " << event.g.threshold
        << " m (limit of the atmosphere model) reached at t = " << t_value << " s";
    run.result.message = msg.str();
  }
}

template bool AllFinite<double>(const StateVector<double>&);
template bool AllFinite<Jet>(const StateVector<Jet>&);
template void EndWithFailure<double>(SimulationStatus, const std::string&,
                                     SimulationResult<double>*);
template void EndWithFailure<Jet>(SimulationStatus, const std::string&, SimulationResult<Jet>*);
template void EndAtTerminalEvent<double>(const TerminalEvent&, const double&,
                                         const StateVector<double>&, double, double,
                                         RunContext<double>&);
template void EndAtTerminalEvent<Jet>(const TerminalEvent&, const Jet&, const StateVector<Jet>&,
                                      double, double, RunContext<Jet>&);

}  // namespace sixdof
