#include "simulation/one_step_stepper.h"

#include "sixdof/core/scalar.h"
#include "simulation/attitude_correction.h"

namespace sixdof {

template <typename T, OneStepMethod kMethod>
double OneStepStepper<T, kMethod>::InitialStep(double t0, const StateVector<T>& y0,
                                               const StateVector<T>& f0, double t_end) {
  if constexpr (kMethod == OneStepMethod::kRk4) {
    return o_.fixed_step_s;
  } else {
    if (o_.initial_step_s > 0.0) return o_.initial_step_s;
    const int order = kMethod == OneStepMethod::kDop853 ? 8 : 5;
    return HairerInitialStep<T, kStateSize>(rhs_, t0, y0, f0, o_, t_end, order);
  }
}

template <typename T, OneStepMethod kMethod>
double OneStepStepper<T, kMethod>::Attempt(double t, const StateVector<T>& y,
                                           const StateVector<T>& f, double h, StepTrial<T>* out) {
  if constexpr (kMethod == OneStepMethod::kDopri5) {
    AttemptDopri5Step<T, kStateSize>(rhs_, t, y, f, h, o_.relative_tolerance,
                                     o_.absolute_tolerance, out);
  } else if constexpr (kMethod == OneStepMethod::kDop853) {
    AttemptDop853Step<T, kStateSize>(rhs_, t, y, f, h, o_.relative_tolerance,
                                     o_.absolute_tolerance, out, &stages_[out == &buffers_[0] ? 0 : 1]);
  } else {
    Rk4Step<T, kStateSize>(rhs_, t, y, f, h, &out->y_new, &out->f_new);
    out->dense.SetHermite(t, h, y, f, out->y_new, out->f_new);
    out->error_norm = 0.0;
  }
  return out->error_norm;
}

template <typename T, OneStepMethod kMethod>
void OneStepStepper<T, kMethod>::Start(double t0, const StateVector<T>& y0,
                                       const StateVector<T>& f0, double t_end) {
  Restart(t0, y0, f0);
  controller_.Start(InitialStep(t0, y0, f0, t_end));
}

template <typename T, OneStepMethod kMethod>
void OneStepStepper<T, kMethod>::Restart(double t, const StateVector<T>& y,
                                         const StateVector<T>& f) {
  t_ = t;
  buffers_[current_].y_new = y;
  buffers_[current_].f_new = f;
}

template <typename T, OneStepMethod kMethod>
StepKind OneStepStepper<T, kMethod>::Advance(double t_end) {
  StepProposal p;
  if (!controller_.Propose(t_, t_end, &p, &failure_)) return StepKind::kFailed;
  const StepTrial<T>& start = buffers_[current_];
  StepTrial<T>& trial = buffers_[1 - current_];
  const double error_norm = Attempt(t_, start.y_new, start.f_new, p.h, &trial);
  if (!controller_.Accept(error_norm)) return StepKind::kRejected;
  const double t1 = p.last ? t_end : t_ + p.h;
  if (o_.orthogonality_correction) {
    CorrectAttitude(o_.orthogonality_iterations, &trial.y_new);
    trial.f_new = rhs_(t1, trial.y_new);
    // DOP853: f at the uncorrected point (the dense output's 13th stage) only if it is used.
    if constexpr (kMethod == OneStepMethod::kDop853) trial.dense.pending = &stages_[1 - current_];
  } else if constexpr (kMethod == OneStepMethod::kDop853) {
    FinishDop853Step(&trial, &stages_[1 - current_]);
  }
  view_ = {t_, t1, p.h, p.last, &start.y_new, &trial.y_new, &trial.f_new, &trial.dense};
  current_ = 1 - current_;
  t_ = t1;
  return StepKind::kCommitted;
}

template class OneStepStepper<double, OneStepMethod::kDopri5>;
template class OneStepStepper<Jet, OneStepMethod::kDopri5>;
template class OneStepStepper<double, OneStepMethod::kDop853>;
template class OneStepStepper<Jet, OneStepMethod::kDop853>;
template class OneStepStepper<double, OneStepMethod::kRk4>;
template class OneStepStepper<Jet, OneStepMethod::kRk4>;

}  // namespace sixdof
