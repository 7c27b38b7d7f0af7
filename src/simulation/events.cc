#include "simulation/events.h"

#include <cmath>

#include "sixdof/core/scalar.h"
#include "dynamics/launcher_dynamics.h"
#include "dynamics/powered_dynamics.h"

namespace sixdof {

std::vector<TerminalEvent> MakeTerminalEvents(const TerminationOptions& termination,
                                              const AtmosphereModel& atmosphere) {
  std::vector<TerminalEvent> events;
  if (termination.altitude_m) {
    events.push_back({{EventQuantity::kAltitude, *termination.altitude_m, true},
                      SimulationStatus::kCompleted, TerminationReason::kAltitude});
  }
  if (termination.total_aoa_rad) {
    events.push_back({{EventQuantity::kTotalAoa, *termination.total_aoa_rad, false},
                      SimulationStatus::kCompleted, TerminationReason::kTotalAngleOfAttack});
  }
  if (std::isfinite(atmosphere.MinAltitudeM())) {
    events.push_back({{EventQuantity::kAltitude, atmosphere.MinAltitudeM(), true},
                      SimulationStatus::kOutsideAtmosphereModel, TerminationReason::kNone});
  }
  if (std::isfinite(atmosphere.MaxAltitudeM())) {
    events.push_back({{EventQuantity::kAltitude, atmosphere.MaxAltitudeM(), false},
                      SimulationStatus::kOutsideAtmosphereModel, TerminationReason::kNone});
  }
  return events;
}

template <typename T>
T EvaluateEvent(const EventFunction& event, const Model<T>& model, double t,
                const StateVector<T>& y) {
  T quantity = T(0.0);  // (every quantity is a case below; GCC 12 cannot see it)
  switch (event.quantity) {
    case EventQuantity::kAltitude: {
      const Vec3<T> p_E = model.earth.CalcR_IE(t).transpose() * PositionI(y);  // t: double
      quantity = model.earth.CalcLocalVertical(p_E, EarthModel::VerticalDetail::kHeight)
                     .position.altitude_m;
      break;
    }
    case EventQuantity::kTotalAoa:
      quantity = CalcFlightCondition(model, T(t), y).aero.total_aoa_rad;
      break;
    case EventQuantity::kTime:
      quantity = T(t);
      break;
    case EventQuantity::kLauncherTravel:
      quantity = LauncherTravel(model, T(t), y);
      break;
    case EventQuantity::kLauncherDrive:
      quantity = CalcLauncherDrive(model, T(t), y);
      break;
    case EventQuantity::kVerticalSpeed:
      quantity = -CalcFlightCondition(model, T(t), y).v_earth_N.z();
      break;
  }
  const T g = quantity - T(event.threshold);
  return event.falling ? g : -g;
}

template double EvaluateEvent<double>(const EventFunction&, const Model<double>&, double,
                                      const StateVector<double>&);
template Jet EvaluateEvent<Jet>(const EventFunction&, const Model<Jet>&, double,
                                const StateVector<Jet>&);

}  // namespace sixdof
