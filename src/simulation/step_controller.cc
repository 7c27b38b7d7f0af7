#include "simulation/step_controller.h"

#include <iomanip>
#include <sstream>
#include <string>

#include "sixdof/input/value_text.h"

namespace sixdof {

bool ReachesFinalTime(double t_new, double t_end, bool exact) {
  const double margin = exact ? 0.0 : 1e-13 * std::max(1.0, std::abs(t_end));
  return t_new >= t_end - margin;
}

bool AdvancesTime(double t, double h, StepFailure* failure) {
  if (t + h != t) return true;
  std::ostringstream message;
  message << "step " << h << " s does not advance t = " << std::setprecision(17) << t
          << " s (below the resolution of t in double)";
  *failure = {SimulationStatus::kStepUnderflow, message.str()};
  return false;
}

bool Dopri5Controller::Propose(double t, double t_end, StepProposal* proposal,
                               StepFailure* failure) {
  if (rejected_ && h_ < min_step_s_) {  // the error control's step after a rejection
    *failure = {SimulationStatus::kStepUnderflow,
                "error control needs a step below min_step_s = " + FormatDouble(min_step_s_) +
                    " s at t = " + FormatDouble(t) + " s"};
    return false;
  }
  if (max_step_s_ > 0.0) h_ = std::min(h_, max_step_s_);
  proposal->last = ReachesFinalTime(t + h_, t_end, rejected_);
  if (proposal->last) h_ = t_end - t;
  if (!proposal->last && h_ < min_step_s_) {
    *failure = {SimulationStatus::kStepUnderflow, "step " + FormatDouble(h_) +
                                                      " s below min_step_s at t = " +
                                                      FormatDouble(t) + " s"};
    return false;
  }
  proposal->h = h_;
  return proposal->last || AdvancesTime(t, h_, failure);
}

bool Dopri5Controller::Accept(double error_norm) {
  if (!std::isfinite(error_norm) || error_norm > 1.0) {
    h_ *= std::isfinite(error_norm) ? std::max(c_.fac_min, 0.9 * std::pow(error_norm, -c_.exponent))
                                    : 0.25;
    rejected_ = true;
    limit_growth_ = true;
    return false;
  }
  rejected_ = false;
  error_norm_ = error_norm;
  return true;
}

void Dopri5Controller::Grow() {
  const double fac_max = limit_growth_ ? 1.0 : c_.fac_max;
  const double factor =
      error_norm_ == 0.0
          ? fac_max
          : std::min(fac_max, std::max(c_.fac_min, 0.9 * std::pow(error_norm_, -c_.exponent)));
  h_ *= factor;
  limit_growth_ = false;
}

bool FixedStepController::Propose(double t, double t_end, StepProposal* proposal,
                                  StepFailure* failure) {
  if (max_step_s_ > 0.0) h_ = std::min(h_, max_step_s_);
  proposal->last = ReachesFinalTime(t + h_, t_end);
  if (proposal->last) h_ = t_end - t;
  proposal->h = h_;
  return proposal->last || AdvancesTime(t, h_, failure);
}

}  // namespace sixdof
