#pragma once
// What a simulation returns: the sampled trajectory, why it stopped, and statistics.
// Numerical failures are statuses here, never exceptions.

#include <string>
#include <vector>

#include "sixdof/dynamics/state.h"

namespace sixdof {

enum class SimulationStatus {
  kCompleted,              ///< a termination condition was reached
  kStepUnderflow,          ///< the error control asked for a step below min_step_s
  kMaxSteps,               ///< the step guard was reached
  kNonFiniteState,         ///< NaN or infinity in the state or its derivative
  kOutsideAtmosphereModel, ///< the vehicle left the altitude range of the atmosphere model
  kInterrupted,            ///< SIGINT/SIGTERM with IntegratorOptions::stop_on_interrupt
  kTimeLimit,              ///< IntegratorOptions::max_wall_time_s exceeded
  kSeparationOnLauncher,   ///< a stage separated before the vehicle had left its launcher
};

enum class TerminationReason {
  kNone,           ///< did not complete (see status)
  kFinalTime,      ///< t = t_t
  kAltitude,       ///< h = h_t
  kTotalAngleOfAttack,  ///< alpha_bar = alpha_bar_t
};

const char* ToString(SimulationStatus status);
const char* ToString(TerminationReason reason);

struct IntegratorStats {
  long steps = 0;           ///< accepted steps
  long rejected_steps = 0;
  long rhs_evaluations = 0;
  double min_step_s = 0.0;  ///< smallest and largest accepted step
  double max_step_s = 0.0;
};

template <typename T>
struct TrajectorySample {
  T time_s;
  StateVector<T> state;
  double step_s;  ///< the integration step in use when the sample was taken
  int stage = 0;  ///< the flying stage's index (Model::Stage; 0 without staging)
};

/// A switching event of the run (a powered vehicle's ignition, burnout, rail exit, apogee):
/// where the driver cut the step for it.
template <typename T>
struct EventRecord {
  std::string name;  ///< "rail_exit", "ignition_1", "burnout_1", "apogee"
  double time_s;
  StateVector<T> state;
  int stage = 0;  ///< the stage flying just before the event (Model::Stage)
};

template <typename T>
struct SimulationResult {
  SimulationStatus status = SimulationStatus::kCompleted;
  TerminationReason reason = TerminationReason::kNone;
  std::string message;  ///< human-readable detail of the status
  std::vector<TrajectorySample<T>> samples;  ///< first = initial, last = final state
  IntegratorStats stats;
  std::vector<EventRecord<T>> events;  ///< in time order

  bool ok() const { return status == SimulationStatus::kCompleted; }
  const TrajectorySample<T>& final_sample() const { return samples.back(); }
};

}  // namespace sixdof
