#pragma once
// FNOL-3 (simulation/fnol3.h: the report's Runge-Kutta / Adams-Moulton with the ENE band
// logic, Table 7) behind the driver's stepper interface (simulation/stepper.h). One Advance
// is one of the listing's steps: a plain or Adams-Moulton step (one piece) or a Runge-Kutta
// pair (two pieces), or a restart from the last saved point (labels 101-115: a rejection).
// Each piece gets a cubic Hermite over [t0, t1] for sampling and event location. Positions
// and velocities are checked in fnol3_length_unit_m (0.3048: the report's feet), and DERIV's
// flush of |C(I)| <= 1e-7 leaves such components out of the check (labels 25-28, 885).
// FNOL-3 ends a run by the listing's secant iterations (simulation/secant_termination.h),
// whose plain Runge-Kutta steps are IterationStep (labels 78-82).

#include <array>
#include <vector>

#include "sixdof/simulation/scenario.h"
#include "simulation/fnol3.h"
#include "simulation/right_hand_side.h"
#include "simulation/step_view.h"

namespace sixdof {

template <typename T>
class Fnol3ListingStepper {
 public:
  using Core = Fnol3Stepper<T, kStateSize>;
  using Piece = Fnol3Piece<T, kStateSize>;

  Fnol3ListingStepper(const IntegratorOptions& options, RightHandSide<T>& rhs);

  /// Labels 1-28: the first step is G = fixed_step_s.
  void Start(double t0, const StateVector<T>& y0, const StateVector<T>& f0, double t_end);
  StepKind Advance(double t_end);
  int pieces() const { return static_cast<int>(pieces_.size()); }
  StepView<T> piece(int i);
  void Continue() {}
  /// Runge-Kutta start again (NB = 1) from (t, y), e.g. after the force-free switch.
  void Restart(double t, const StateVector<T>& y, const StateVector<T>& f) {
    core_.Restart(t, y, f);
  }
  /// Labels 78-82: one plain Runge-Kutta step of h (may be negative), corrected.
  Piece IterationStep(double t, const StateVector<T>& y, const StateVector<T>& f, double h) const {
    return core_.IterationStep(t, y, f, h);
  }

  double t() const { return core_.t(); }
  const StateVector<T>& y() const { return core_.y(); }
  double h() const { return core_.h(); }
  const StepFailure& failure() const { return failure_; }

 private:
  double min_step_s_;
  Core core_;
  std::vector<Piece> pieces_;
  std::array<DenseSegment<T, kStateSize>, 2> segments_;  ///< Hermite of pieces_[i]
  StepFailure failure_;
};

}  // namespace sixdof
