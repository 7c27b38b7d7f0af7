#pragma once
// What a stepper hands the driver (simulation/stepper.h): the outcome of one call, and each
// committed step as a view into the stepper's storage, valid until its next call.

#include <string>

#include "sixdof/dynamics/state.h"
#include "sixdof/simulation/simulation_result.h"
#include "simulation/dense_segment.h"

namespace sixdof {

enum class StepKind {
  kCommitted,  ///< one or more committed steps (Stepper::pieces())
  kRejected,   ///< an attempt was rejected (counted in rejected_steps); the stepper tries again
  kFailed,     ///< the run cannot go on (Stepper::failure()); the state is Stepper::t(), y()
};

/// Why a stepper cannot go on: a status of SimulationResult and its message.
struct StepFailure {
  SimulationStatus status = SimulationStatus::kStepUnderflow;
  std::string message;
};

/// One committed step [t0, t1] with the state at both ends and its continuous extension.
template <typename T>
struct StepView {
  double t0 = 0.0;
  double t1 = 0.0;
  double h = 0.0;      ///< the step used (FNOL-3's termination iterations: may be negative)
  bool final = false;  ///< ends exactly at the final time t_t
  const StateVector<T>* y0 = nullptr;
  const StateVector<T>* y1 = nullptr;  ///< after TERM's [l_B] correction
  const StateVector<T>* f1 = nullptr;  ///< f(t1, y1)
  const DenseSegment<T, kStateSize>* dense = nullptr;  ///< over [t0, t0 + h]
};

}  // namespace sixdof
