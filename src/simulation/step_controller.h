#pragma once
// Step-size control of the one-step methods (simulation/one_step_stepper.h), on value parts
// only, so that double and Jet runs take the same steps:
//   Dopri5Controller     Hairer's controller (Solving ODEs I, II.4): accept when the error
//                        norm is <= 1, h <- h max(0.2, 0.9 err^-1/5) after a rejection,
//                        h <- h min(5, max(0.2, 0.9 err^-1/5)) after an accepted step (no
//                        growth right after a rejection); Hairer's starting step. DOP853 uses
//                        the same with exponent 1/8 and factors in [0.333, 6] (its code).
//   FixedStepController  a constant step (RK4).
// Both clamp the step to max_step_s, end the last step exactly at t_t, and end the run with
// step_underflow when a step does not advance t in double (t + h == t). FNOL-3's ENE band
// logic is intertwined with its listing and stays in its stepper (simulation/fnol3.h).

#include <algorithm>
#include <cmath>

#include "sixdof/simulation/scenario.h"
#include "simulation/dopri5_step.h"
#include "simulation/step_view.h"

namespace sixdof {

/// A step to attempt from t: h, and whether it was shortened to end at t_t.
struct StepProposal {
  double h = 0.0;
  bool last = false;
};

/// True when a step from t to t_new reaches t_t, or ends within 1e-13 max(1, |t_t|) of it
/// (no sliver of a last step). With `exact` (a retry after a rejection) only t_new >= t_t
/// counts: t may already lie within that margin (a run starting at 1e16 s), and a shrunk step
/// snapped back to the whole remainder would retry the rejected step forever.
bool ReachesFinalTime(double t_new, double t_end, bool exact = false);

/// Sets *failure (step_underflow) and returns false when t + h == t in double.
bool AdvancesTime(double t, double h, StepFailure* failure);

/// The constants of an error-controlled method's step-size rule: h <- h clamp(0.9 err^-e,
/// fac_min, fac_max) (after a rejection the upper bound is 1, and only fac_min applies).
struct ErrorControl {
  double exponent = 0.2;  ///< 1 / (q + 1), q the lower order of the pair
  double fac_min = 0.2;
  double fac_max = 5.0;
};

inline constexpr ErrorControl kDopri5Control{0.2, 0.2, 5.0};
inline constexpr ErrorControl kDop853Control{0.125, 0.333, 6.0};

class Dopri5Controller {
 public:
  explicit Dopri5Controller(const IntegratorOptions& options, ErrorControl control = kDopri5Control)
      : min_step_s_(options.min_step_s), max_step_s_(options.max_step_s), c_(control) {}

  void Start(double h0) { h_ = h0; }
  /// The step to attempt from t (clamped, shortened to end at t_end); false with *failure when
  /// it is below min_step_s (the last step excepted) or does not advance t.
  bool Propose(double t, double t_end, StepProposal* proposal, StepFailure* failure);
  /// After an attempt with this error norm: true to accept; false to reject and shrink.
  bool Accept(double error_norm);
  /// After an accepted step that ran to its end (not cut by a switching event): growth.
  void Grow();
  double h() const { return h_; }

 private:
  double min_step_s_;
  double max_step_s_;  ///< 0: none
  ErrorControl c_;
  double h_ = 0.0;
  double error_norm_ = 0.0;    ///< of the last accepted step
  bool rejected_ = false;      ///< the last attempt was rejected
  bool limit_growth_ = false;  ///< a rejection since the last growth: factor at most 1
};

class FixedStepController {
 public:
  explicit FixedStepController(const IntegratorOptions& options)
      : max_step_s_(options.max_step_s) {}

  void Start(double h0) { h_ = h0; }
  bool Propose(double t, double t_end, StepProposal* proposal, StepFailure* failure);
  bool Accept(double /*error_norm*/) { return true; }
  void Grow() {}
  double h() const { return h_; }

 private:
  double max_step_s_;  ///< 0: none
  double h_ = 0.0;
};

/// Hairer's starting step (Solving ODEs I, II.4): h0 = 0.01 d0 / d1 (1e-6 when d0 or d1 <
/// 1e-5), then h = min(100 h0, (0.01 / max(d1, d2))^(1/order)), d2 = ||f(t0 + h0, y0 + h0 f0)
/// - f0|| / h0, in the error norm's weights; at most max_step_s. One evaluation of rhs. The
/// order is the method's (5 for DOPRI5, 8 for DOP853).
template <typename T, int N, typename Rhs>
double HairerInitialStep(Rhs&& rhs, double t0, const Eigen::Matrix<T, N, 1>& y0,
                         const Eigen::Matrix<T, N, 1>& f0, const IntegratorOptions& o,
                         double t_end, int order = 5) {
  using V = Eigen::Matrix<T, N, 1>;
  const double rtol = o.relative_tolerance, atol = o.absolute_tolerance;
  const double d0 = WeightedRmsNorm<T, N>(y0, y0, y0, rtol, atol);
  const double d1 = WeightedRmsNorm<T, N>(f0, y0, y0, rtol, atol);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, t_end - t0);
  const V y1 = y0 + T(h0) * f0;
  const V f1 = rhs(t0 + h0, y1);
  const double d2 = WeightedRmsNorm<T, N>(V(f1 - f0), y0, y0, rtol, atol) / h0;
  const double dmax = std::max(d1, d2);
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3)
                                  : std::pow(0.01 / dmax, 1.0 / static_cast<double>(order));
  double h = std::min(100.0 * h0, h1);
  if (o.max_step_s > 0.0) h = std::min(h, o.max_step_s);
  return h;
}

}  // namespace sixdof
