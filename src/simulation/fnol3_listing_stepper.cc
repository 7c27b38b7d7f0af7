#include "simulation/fnol3_listing_stepper.h"

#include <cmath>
#include <string>

#include "sixdof/core/scalar.h"
#include "simulation/attitude_correction.h"
#include "simulation/step_controller.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

Fnol3Options MakeOptions(const IntegratorOptions& o) {
  Fnol3Options f;
  f.mode = o.fnol3_mode;
  f.ene = o.fnol3_ene;
  f.error_control = o.fnol3_error_control;
  f.initial_step = o.fixed_step_s;
  f.zero_below = 1e-7;  // DERIV's flush of |C(I)| <= 1e-7 (labels 25-28), see fnol3.h
  return f;
}

/// Positions and velocities in the listing's length unit; the rest (direction cosines,
/// rad/s, rad) are the same in both unit systems.
template <typename T>
typename Fnol3Stepper<T, kStateSize>::Units MakeUnits(const IntegratorOptions& o) {
  auto u = Fnol3Stepper<T, kStateSize>::Units::Ones().eval();
  for (int i = 0; i < 6; ++i) u(state_index::kPosition + i) = o.fnol3_length_unit_m;
  return u;
}

template <typename T>
typename Fnol3Stepper<T, kStateSize>::Correct MakeCorrection(const IntegratorOptions& o) {
  if (!o.orthogonality_correction) return {};
  const int iterations = o.orthogonality_iterations;
  return [iterations](double, StateVector<T>* y) { CorrectAttitude(iterations, y); };
}

}  // namespace

template <typename T>
Fnol3ListingStepper<T>::Fnol3ListingStepper(const IntegratorOptions& options,
                                            RightHandSide<T>& rhs)
    : min_step_s_(options.min_step_s),
      core_(MakeOptions(options), MakeUnits<T>(options),
            [&rhs](double t, const StateVector<T>& y) { return rhs(t, y); },
            MakeCorrection<T>(options)) {}

template <typename T>
void Fnol3ListingStepper<T>::Start(double t0, const StateVector<T>& y0,
                                   const StateVector<T>& f0, double /*t_end*/) {
  core_.Start(t0, y0, f0);
}

template <typename T>
StepKind Fnol3ListingStepper<T>::Advance(double t_end) {
  if (std::abs(core_.h()) < min_step_s_) {
    failure_ = {SimulationStatus::kStepUnderflow,
                "FNOL-3 step " + FormatDouble(core_.h()) + " s below min_step_s at t = " +
                    FormatDouble(core_.t()) + " s"};
    return StepKind::kFailed;
  }
  // FNOL-3 shortens a step that reaches t_t itself; any other step must advance t.
  if (!ReachesFinalTime(core_.t() + core_.h(), t_end) &&
      !AdvancesTime(core_.t(), core_.h(), &failure_)) {
    return StepKind::kFailed;
  }
  switch (core_.Advance(t_end, &pieces_)) {
    case Core::Outcome::kStepFloor:
      failure_ = {SimulationStatus::kStepUnderflow,
                  "FNOL-3 restarted 10 times at its step floor 1e-6 |t| (NG = 10) at t = " +
                      FormatDouble(core_.t()) + " s"};
      return StepKind::kFailed;
    case Core::Outcome::kRestarted:
      return StepKind::kRejected;
    case Core::Outcome::kAdvanced:
      break;
  }
  return StepKind::kCommitted;
}

template <typename T>
StepView<T> Fnol3ListingStepper<T>::piece(int i) {
  const Piece& p = pieces_[static_cast<std::size_t>(i)];
  DenseSegment<T, kStateSize>& seg = segments_[static_cast<std::size_t>(i)];
  seg.SetHermite(p.t0, p.h, p.y0, p.f0, p.y1, p.f1);
  return {p.t0, p.t1, p.h, p.final, &p.y0, &p.y1, &p.f1, &seg};
}

template class Fnol3ListingStepper<double>;
template class Fnol3ListingStepper<Jet>;

}  // namespace sixdof
