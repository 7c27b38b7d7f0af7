#pragma once
// The one-step methods behind the driver (simulation/stepper.h): DOPRI5 with its error
// control and 4th-order dense output, DOP853 with its error control and 7th-order dense output
// (simulation/dop853_step.h), and classical RK4 at a fixed step with a cubic Hermite.
// A method is its first step, its attempt (simulation/dopri5_step.h) and its controller
// (simulation/step_controller.h); the stepper around them is shared: the attempt, TERM's
// [l_B] correction of the accepted state followed by a new derivative (DOPRI5's
// first-same-as-last stage does not see the correction), and two buffers that alternate as
// start and end of a step, so committing a step copies nothing.

#include <array>
#include <type_traits>

#include "sixdof/simulation/scenario.h"
#include "simulation/dop853_step.h"
#include "simulation/dopri5_step.h"
#include "simulation/right_hand_side.h"
#include "simulation/step_controller.h"
#include "simulation/step_view.h"

namespace sixdof {

/// An attempt's result; RK4 fills the same record with error_norm = 0 and a cubic Hermite.
template <typename T>
using StepTrial = Dopri5Result<T, kStateSize>;

enum class OneStepMethod { kDopri5, kDop853, kRk4 };

template <typename T, OneStepMethod kMethod>
class OneStepStepper {
 public:
  static constexpr bool kAdaptive = kMethod != OneStepMethod::kRk4;
  using Controller = std::conditional_t<kAdaptive, Dopri5Controller, FixedStepController>;

  OneStepStepper(const IntegratorOptions& options, RightHandSide<T>& rhs)
      : o_(options), rhs_(rhs), controller_(MakeController(options)) {}

  void Start(double t0, const StateVector<T>& y0, const StateVector<T>& f0, double t_end);
  StepKind Advance(double t_end);
  int pieces() const { return 1; }
  StepView<T> piece(int /*i*/) const { return view_; }
  void Continue() { controller_.Grow(); }
  void Restart(double t, const StateVector<T>& y, const StateVector<T>& f);

  double t() const { return t_; }
  const StateVector<T>& y() const { return buffers_[current_].y_new; }
  double h() const { return controller_.h(); }
  const StepFailure& failure() const { return failure_; }

 private:
  static Controller MakeController(const IntegratorOptions& options) {
    if constexpr (kMethod == OneStepMethod::kDop853) return Controller(options, kDop853Control);
    else return Controller(options);
  }
  /// The first step: initial_step_s or Hairer's (one evaluation); RK4 fixed_step_s.
  double InitialStep(double t0, const StateVector<T>& y0, const StateVector<T>& f0,
                     double t_end);
  /// One step of h from (t, y, f) into *out; returns the error norm (<= 1 accepts).
  double Attempt(double t, const StateVector<T>& y, const StateVector<T>& f, double h,
                 StepTrial<T>* out);

  struct NoStages {};
  /// DOP853: the stages each buffer's dense output is completed from (on first use).
  using Stages = std::conditional_t<kMethod == OneStepMethod::kDop853,
                                    Dop853Dense<T, kStateSize, RightHandSide<T>&>, NoStages>;

  const IntegratorOptions& o_;
  RightHandSide<T>& rhs_;
  Controller controller_;
  std::array<StepTrial<T>, 2> buffers_;  ///< buffers_[current_]: the state at t_
  std::array<Stages, 2> stages_;         ///< of buffers_[i]
  int current_ = 0;
  double t_ = 0.0;
  StepView<T> view_;
  StepFailure failure_;
};

template <typename T>
using Dopri5Stepper = OneStepStepper<T, OneStepMethod::kDopri5>;
template <typename T>
using Dop853Stepper = OneStepStepper<T, OneStepMethod::kDop853>;
template <typename T>
using Rk4Stepper = OneStepStepper<T, OneStepMethod::kRk4>;

}  // namespace sixdof
