#pragma once
// The right-hand side f(t, y) as the steppers see it: the equations of motion of the model in
// the current flight phase, counting its evaluations (summary.json's rhs_evaluations). The
// phase is what a switching event changes (simulation/event_set.h); it is held fixed within
// a step, so that a change is located as an event and results do not depend on the steps.

#include "sixdof/dynamics/dynamics.h"

namespace sixdof {

/// The model state that switching events change.
struct FlightPhase {
  AeroSwitch aero = AeroSwitch::kOn;  ///< report option c: off above the force-free altitude A_H
  Constraint constraint = Constraint::kFree;  ///< on the launcher until rail exit (issue #13)
  int stage = 0;  ///< the flying stage's index (Model::Stage): the separations passed
};

template <typename T>
class RightHandSide {
 public:
  /// `evaluations` counts every call (the run's IntegratorStats::rhs_evaluations).
  RightHandSide(const Model<T>& model, long* evaluations)
      : model_(model), evaluations_(evaluations) {}

  StateVector<T> operator()(double t, const StateVector<T>& y) {
    ++*evaluations_;
    return CalcTimeDerivatives<T>(model_.Stage(phase.stage), T(t), y, nullptr, nullptr,
                                   phase.aero, phase.constraint);
  }

  const Model<T>& model() const { return model_; }

  FlightPhase phase;

 private:
  const Model<T>& model_;
  long* evaluations_;
};

}  // namespace sixdof
