#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

const char* ToString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kCompleted: return "completed";
    case SimulationStatus::kStepUnderflow: return "step_underflow";
    case SimulationStatus::kMaxSteps: return "max_steps";
    case SimulationStatus::kNonFiniteState: return "non_finite_state";
    case SimulationStatus::kOutsideAtmosphereModel: return "outside_atmosphere_model";
    case SimulationStatus::kInterrupted: return "interrupted";
    case SimulationStatus::kTimeLimit: return "time_limit";
    case SimulationStatus::kSeparationOnLauncher: return "separation_on_launcher";
  }
  return "unknown";
}

const char* ToString(TerminationReason reason) {
  switch (reason) {
    case TerminationReason::kNone: return "none";
    case TerminationReason::kFinalTime: return "final_time";
    case TerminationReason::kAltitude: return "altitude";
    case TerminationReason::kTotalAngleOfAttack: return "total_angle_of_attack";
  }
  return "unknown";
}

}  // namespace sixdof
