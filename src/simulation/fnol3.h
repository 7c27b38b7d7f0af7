#pragma once
// FNOL-3, the integrator of NOLTR 64-225 (Table 7; Appendix A item 6; the FORTRAN IV version of
// FNOL-2, reference 5): classical Runge-Kutta for the first four steps, then the fourth-order
// Adams-Bashforth predictor / Adams-Moulton corrector (PECE), with the listing's step control.
// Generic on the scalar T (value parts decide steps) and the dimension N, like dopri5_step.h.
//
// Modes (J = KY(3), labels 14-21, 29, 85):
//   J = 2  Runge-Kutta start (4 steps) then Adams-Moulton; after every restart the start again.
//   J = 3  Runge-Kutta only, steps taken in pairs with the step-doubling estimate, constant step
//          (the estimates are computed, label 14 -> 21, but never acted on, label 85).
//   else   (J = 1) Runge-Kutta only: constant step when ENE = 0, pairs with the step-doubling
//          estimate and step adjustment when ENE > 0.
// ENE = Y(206) (label 13: NE = ENE truncated, so 0 < ENE < 1 also means a constant step):
//   NE = 0  constant step G (label 16: JA = 4);
//   NE > 0  the estimate of every component is held in [RE2, RE1] = [10^(-ENE-3), 10^(-ENE)]
//           (labels 18-20), absolute, relative or mixed per ERROR = Y(205) (= EC, label 886):
//           EC < 0 absolute, EC = 0 relative, EC > 0 absolute where |y_i| <= EC.
// The estimates (ERROR(I), labels 57 and 145), both ~ (exact - computed):
//   Runge-Kutta pair: two steps of h against one of 2h, (y_hh - y_2h)/15;
//   Adams-Moulton:    (y_predicted - y_corrected)/14.
//
// Label -> code map (JA is the listing's Runge-Kutta sub-state: 1 start of a pair, 2 second
// step of a pair, 3 the 2h comparison step, 4 a plain step):
//   1-13, 22-28   Start()                    200 (YD = Y), 26 (DERIV)
//   14-21         the constructor (JA, RE1, RE2, REM)
//   29, 129-136   Advance(): NB counting (NB = 6: history EF1-EF3 from YB(.,3..5); NB > 6: 10)
//   30-36, 48-65  RungeKuttaPair(): 31-33 save YA/DA, 48-54 first step of h (YC), 35-36 and
//                 60-65 the 2h step (YP), 55-58 the second step of h and ERROR/15
//   37-47         Rk4Increment()  (also 66-68: JA = 4, PlainStep())
//   137-149       AdamsStep()
//   681-72        Finish(): Y = YD, XD = XD + H, TERM (the [l_B] correction), DERIV
//   83-99, 116    Check(): HA(I), HB = min HA(I), and the decision (increase, keep, decrease)
//   100, 116      the hysteresis: an increase right after a decrease is declined once (HZ)
//   101-115       Restart (internal): back to YA/DA, XD - 2H (Runge-Kutta) or - H (Adams),
//                 H = HB, NB = 1 (Runge-Kutta start again), the step floor |H| > 1e-6 |t|
//                 (XABS), NG counting restarts at the floor, the tenth ends the run (126)
//   78-82         IterationStep(): the termination iterations' plain Runge-Kutta steps
//                 (simulation/secant_termination.cc does the secant on TERM's function)
//   117-125       output control: the driver's observer (simulation/observer.h), a sample
//                 every KY(9) committed steps
//
// Reading the OCR text:
//  - EC = Y(N+3): FNOL-3's Y is MAIN's C, and with N = 19 this is C(22), which MAIN sets to
//    Y(205) = ERROR just before the call: the error-control switch.
//  - LN = N + MAX0(L, 3) = 22 entries are saved and restored (YA), C(20)-C(22) included; only
//    C(1)-C(19) are integrated and checked (loops to N).
//  - label 145, ERROR = -(YD - YP)/14 with YD the corrected value: (predictor - corrector)/14,
//    the report's T_E = (C^(p) - C^(c))/14; label 57, (YD - YP)/15 with YD two steps of h and YP
//    one of 2h. Both approximate (exact - computed); only |ERROR| is used.
//  - label 99 compares H with HB = min HA(I): HA(I) = H for a component inside the band, so
//    the step grows only when every checked component is below RE2, and shrinks when one is
//    above RE1.
//  - label 886 is a three-way IF on EC (-: absolute, 0: relative, +: test |Y(I)| against EC).
//  - the call in MAIN passes KY(6) as M (Table 8 agrees; Appendix A says KY(16)).
//
// Deviations, each for a reason:
//  - The listing's TERM corrects [l_B] in Y but FNOL-3 carries on from YD (double precision,
//    never reloaded from Y), so in the listing the correction reaches only the printout.
//    The report's option f says the matrix is corrected every step to keep it orthogonal;
//    here `correct` (TERM's correction) changes the state the integration continues from, and
//    the derivative is evaluated after it (one evaluation, as label 70).
//  - A pair (labels 31-58) is committed when its check passes; the listing prints the first
//    step of a pair before the check and may then restart from before it. Termination is
//    tested on committed steps (simulation/driver.cc), so a crossing inside a rejected pair
//    is found again with the smaller step.
//  - The last step (pair) is shortened to end exactly at t_end (the listing stops at the
//    first step with t >= t_t); FNOL-3's own formulas are unchanged otherwise.
//  - `zero_below`: DERIV flushes |C(I)| <= 1e-7 to 0, and label 885 then leaves that
//    component out of the check (HA = 1000); simulation/fnol3_listing_stepper.cc sets 1e-7.
//  - The listing runs in single precision with a double-precision YD; here everything is
//    double (or Jet).

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sixdof/core/scalar.h"

namespace sixdof {

struct Fnol3Options {
  int mode = 2;                  ///< J = KY(3): 1, 2 or 3 (see above)
  double ene = 0.0;              ///< ENE = Y(206)
  double error_control = -1.0;   ///< EC = ERROR = Y(205): < 0 absolute, 0 relative, > 0 mixed
  double initial_step = 0.01;    ///< G = Y(207): the first (ENE = 0: every) step
  double zero_below = 0.0;       ///< |y_i| (in units) at or below this: left out of the check
};

/// One committed step [t0, t1] (h = t1 - t0 may be negative in a termination iteration).
template <typename T, int N>
struct Fnol3Piece {
  using Vector = Eigen::Matrix<T, N, 1>;
  double t0 = 0.0;
  double t1 = 0.0;
  double h = 0.0;
  Vector y0, f0, y1, f1;  ///< y1 after the correction, f1 = f(t1, y1)
  bool final = false;     ///< ends at t_end
};

/// One step-size check (labels 86-99): the largest estimate over the components taken into
/// account (absolute or relative as the check used it) and what the check decided.
struct Fnol3Check {
  enum class Decision { kKeep, kDeclinedIncrease, kIncrease, kDecrease };
  double t = 0.0;             ///< end of the checked step
  double h = 0.0;             ///< its step
  double largest_error = 0.0; ///< max_i of the estimate used for component i
  double new_step = 0.0;      ///< HB
  bool adams = false;         ///< an Adams-Moulton step (else a Runge-Kutta pair)
  Decision decision = Decision::kKeep;
};

template <typename T, int N>
class Fnol3Stepper {
 public:
  using Vector = Eigen::Matrix<T, N, 1>;
  using Units = Eigen::Matrix<double, N, 1>;
  using Rhs = std::function<Vector(double, const Vector&)>;
  using Correct = std::function<void(double, Vector*)>;
  using Piece = Fnol3Piece<T, N>;

  enum class Outcome {
    kAdvanced,   ///< pieces were committed
    kRestarted,  ///< a check changed the step: back to the last saved point (labels 101-115)
    kStepFloor,  ///< the tenth restart at the step floor (label 115 -> 126)
  };

  /// `units(i)`: the unit in which component i's absolute error (and EC) is measured, e.g.
  /// 0.3048 for positions and velocities in metres to control them in the listing's feet.
  Fnol3Stepper(const Fnol3Options& options, const Units& units, Rhs rhs, Correct correct = {})
      : o_(options), units_(units), rhs_(std::move(rhs)), correct_(std::move(correct)) {
    // Labels 13-21.
    const int ne = static_cast<int>(o_.ene);  // NE = ENE (Fortran truncation)
    if (o_.mode == 3) {
      ja_ = 1;  // 14 -> 21: estimates without adjustment
    } else if (ne == 0) {
      ja_ = 4;  // 16: constant step
    } else {
      ja_ = 1;  // 18-21
    }
    adjust_ = ne != 0 && o_.mode != 3;  // labels 83-85
    re1_ = std::pow(10.0, -o_.ene);
    re2_ = std::pow(10.0, -o_.ene - 3.0);
    rem_ = std::pow(10.0, -o_.ene - 1.5);
  }

  /// Labels 1-28: H = G, HZ = H, NB = 1, NG = 0; (t, y) with f = f(t, y).
  void Start(double t, const Vector& y, const Vector& f) {
    h_ = o_.initial_step;
    hz_ = h_;
    ng_ = 0;
    Restart(t, y, f);
  }

  /// Runge-Kutta start again from (t, y) with the current step (label 110: NB = 1), e.g. after
  /// a switching event of the driver changed the aerodynamic loads (the force-free altitude).
  void Restart(double t, const Vector& y, const Vector& f) {
    t_ = t;
    y_ = y;
    f_ = f;
    nb_ = 1;
    error_.setZero();
  }

  /// Takes the listing's next step (or pair of steps) and appends the committed pieces; the
  /// last one ends exactly at t_end.
  Outcome Advance(double t_end, std::vector<Piece>* pieces) {
    pieces->clear();
    if (o_.mode == 2) {
      ++nb_;  // 129
      if (nb_ >= 6) {
        if (nb_ == 6) {  // 131-134: the last three Runge-Kutta derivatives
          ef3_ = yb_[3];
          ef2_ = yb_[4];
          ef1_ = yb_[5];
        } else {
          nb_ = 10;  // 136
        }
        return AdamsStep(t_end, pieces);
      }
    }
    return ja_ == 1 ? RungeKuttaPair(t_end, pieces) : PlainStep(t_end, pieces);
  }

  /// One plain Runge-Kutta step of h (may be negative) from (t, y, f), corrected (labels
  /// 37-47, 66-72): the termination iterations (78-82).
  Piece IterationStep(double t, const Vector& y, const Vector& f, double h) const {
    return Finish(t, h, y, f, Vector(y + Rk4Increment(t, y, f, h)), t + h, false);
  }

  double t() const { return t_; }
  const Vector& y() const { return y_; }
  const Vector& f() const { return f_; }
  double h() const { return h_; }
  /// ERROR(I) of the last step, in the state's units (zero for plain steps).
  const Eigen::Matrix<double, N, 1>& error() const { return error_; }
  bool in_adams_phase() const { return o_.mode == 2 && nb_ >= 6; }
  long restarts() const { return restarts_; }
  int floor_restarts() const { return ng_; }

  /// Called after every check (for tests and diagnostics).
  std::function<void(const Fnol3Check&)> on_check;

 private:
  static double EndEps(double t_end) { return 1e-13 * std::max(1.0, std::abs(t_end)); }

  /// Labels 37-47: the classical Runge-Kutta increment of a step h from (t, y), f = f(t, y).
  Vector Rk4Increment(double t, const Vector& y, const Vector& f, double h) const {
    const double hd2 = 0.5 * h;
    const Vector gi2 = rhs_(t + hd2, Vector(y + f * T(hd2)));    // 38-40
    const Vector gi3 = rhs_(t + hd2, Vector(y + gi2 * T(hd2)));  // 41-43
    const Vector gi4 = rhs_(t + h, Vector(y + gi3 * T(h)));      // 44-46
    return (f + T(2.0) * (gi2 + gi3) + gi4) * T(h / 6.0);         // 47-49 (HD6)
  }

  /// Labels 681-72: the step's end with TERM's correction, then DERIV.
  Piece Finish(double t0, double h, const Vector& y0, const Vector& f0, Vector y1, double t1,
               bool final) const {
    if (correct_) correct_(t1, &y1);
    Piece p;
    p.t0 = t0;
    p.t1 = t1;
    p.h = h;
    p.y0 = y0;
    p.f0 = f0;
    p.f1 = rhs_(t1, y1);
    p.y1 = std::move(y1);
    p.final = final;
    return p;
  }

  void Commit(const Piece& last) {
    t_ = last.t1;
    y_ = last.y1;
    f_ = last.f1;
  }

  /// JA = 4 (labels 37-47, 66-68): one step of H, no estimate.
  Outcome PlainStep(double t_end, std::vector<Piece>* pieces) {
    double h = h_;
    const bool final = t_ + h >= t_end - EndEps(t_end);
    if (final) h = t_end - t_;
    if (o_.mode == 2) yb_[static_cast<std::size_t>(nb_)] = f_;  // 38: YB(I,NB) = D(I)
    pieces->push_back(Finish(t_, h, y_, f_, Vector(y_ + Rk4Increment(t_, y_, f_, h)),
                             final ? t_end : t_ + h, final));
    error_.setZero();  // 68
    Commit(pieces->back());
    return Outcome::kAdvanced;
  }

  /// JA = 1 -> 3 -> 2 -> 1 (labels 30-65): two steps of h and one of 2h from the same start.
  Outcome RungeKuttaPair(double t_end, std::vector<Piece>* pieces) {
    ya_ = y_;  // 31-33
    da_ = f_;
    const double t_a = t_;
    double h = h_;
    const bool final = t_ + 2.0 * h >= t_end - EndEps(t_end);
    if (final) h = 0.5 * (t_end - t_);
    if (o_.mode == 2) yb_[static_cast<std::size_t>(nb_)] = f_;  // 38 (also for the 2h step)
    const Vector yc = y_ + Rk4Increment(t_, y_, f_, h);                   // 48-49 (YC)
    const Vector yp = y_ + Rk4Increment(t_, y_, f_, 2.0 * h);             // 35-36, 60-62 (YP)
    const Piece first = Finish(t_a, h, y_, f_, yc, t_a + h, false);      // 63-65, 681-72
    if (o_.mode == 2) {
      ++nb_;                                                  // 29 -> 129
      yb_[static_cast<std::size_t>(nb_)] = first.f1;          // 38
    }
    const Vector y2 = first.y1 + Rk4Increment(first.t1, first.y1, first.f1, h);  // 55-56
    for (int i = 0; i < N; ++i) error_(i) = Value(y2(i) - yp(i)) / 15.0;         // 57
    const Piece second =
        Finish(first.t1, h, first.y1, first.f1, y2, final ? t_end : first.t1 + h, final);
    if (adjust_ && !final) {  // 83-85 (JA = 1 after label 58)
      double hb = 0.0;
      if (!Check(second.y1, second.t1, h, false, &hb)) return RestartAt(t_a, false, hb);
    }
    pieces->push_back(first);
    pieces->push_back(second);
    Commit(second);
    return Outcome::kAdvanced;
  }

  /// Labels 137-149: predictor, one evaluation, corrector, estimate; then 681-72.
  Outcome AdamsStep(double t_end, std::vector<Piece>* pieces) {
    if (t_ + h_ >= t_end - EndEps(t_end)) {
      // The last step, shortened to t_end: one plain Runge-Kutta step (the formulas below
      // need equal steps).
      const double h = t_end - t_;
      pieces->push_back(Finish(t_, h, y_, f_, Vector(y_ + Rk4Increment(t_, y_, f_, h)), t_end,
                               true));
      error_.setZero();
      Commit(pieces->back());
      return Outcome::kAdvanced;
    }
    const double h = h_;
    const T hd24(h / 24.0);  // 137
    const Vector yp =
        y_ + (T(55.0) * f_ - T(59.0) * ef1_ + T(37.0) * ef2_ - T(9.0) * ef3_) * hd24;  // 138
    const Vector ef = rhs_(t_ + h, yp);                                                 // 139
    ya_ = y_;  // 140-142
    da_ = f_;
    const double t_a = t_;
    const Vector yc = y_ + (T(9.0) * ef + T(19.0) * f_ - T(5.0) * ef1_ + ef2_) * hd24;  // 143-144
    for (int i = 0; i < N; ++i) error_(i) = -Value(yc(i) - yp(i)) / 14.0;             // 145
    ef3_ = ef2_;  // 146-148
    ef2_ = ef1_;
    ef1_ = f_;
    const Piece piece = Finish(t_, h, y_, f_, yc, t_ + h, false);  // 149 -> 681-72
    if (adjust_ && ja_ == 1) {  // 83-85
      double hb = 0.0;
      if (!Check(piece.y1, piece.t1, h, true, &hb)) return RestartAt(t_a, true, hb);
    }
    pieces->push_back(piece);
    Commit(piece);
    return Outcome::kAdvanced;
  }

  /// Labels 86-100, 116: true to keep the step; false to restart with *hb.
  bool Check(const Vector& y_new, double t_new, double h, bool adams, double* hb) {
    double smallest = std::numeric_limits<double>::infinity();
    double largest_error = 0.0;
    for (int i = 0; i < N; ++i) {
      const double y = Value(y_new(i)) / units_(i);
      double ha;
      if (std::abs(y) <= o_.zero_below) {
        ha = 1000.0;  // 885
      } else {
        const double e_abs = std::abs(error_(i) / units_(i));
        const double ec = o_.error_control;
        const bool absolute = ec < 0.0 || (ec > 0.0 && std::abs(y) <= ec);  // 886, 87
        const double e = absolute ? e_abs : e_abs / std::abs(y);            // 880 / 890
        largest_error = std::max(largest_error, e);
        // 880-882, 890-892: outside [RE2, RE1] the step that would bring the estimate to
        // REM = 10^(-ENE-1.5), the band's geometric middle, for a fifth-order local error.
        ha = (e < re2_ || e > re1_) ? h * std::pow(rem_ / (e + 1e-10), 0.2) : h;  // 94
      }
      smallest = std::min(smallest, ha);  // 96-98
    }
    *hb = smallest;
    Fnol3Check check{t_new, h, largest_error, smallest, adams, Fnol3Check::Decision::kKeep};
    bool keep = true;
    if (h < smallest) {       // 99: an increase is wanted
      if (hz_ <= h) {         // 100
        check.decision = Fnol3Check::Decision::kIncrease;
        keep = false;
      } else {
        hz_ = h;              // 116: declined once after a decrease
        check.decision = Fnol3Check::Decision::kDeclinedIncrease;
      }
    } else if (h > smallest) {
      check.decision = Fnol3Check::Decision::kDecrease;
      keep = false;
    }
    if (on_check) on_check(check);
    return keep;
  }

  /// Labels 101-115: back to the saved start (YA, DA at t_a) with H = HB and NB = 1.
  Outcome RestartAt(double t_a, bool adams, double hb) {
    y_ = ya_;  // 101-103
    f_ = da_;  // (label 109's DERIV gives DA again)
    t_ = t_a;  // 104-107: XD - H (Adams) or XD - 2H (Runge-Kutta)
    if (!adams) hz_ = h_;  // 108 (the Adams path 105-106 skips it)
    h_ = hb;   // 109
    nb_ = 1;   // 110
    error_.setZero();
    ++restarts_;
    const double xabs = std::abs(1e-6 * t_);  // 111-112: the step floor
    if (std::abs(h_) <= xabs) {
      ++ng_;                            // 113
      h_ = std::copysign(xabs, hb);     // 114
      if (ng_ >= 10) return Outcome::kStepFloor;  // 115 -> 126
    }
    return Outcome::kRestarted;
  }

  Fnol3Options o_;
  Units units_;
  Rhs rhs_;
  Correct correct_;
  int ja_ = 4;
  bool adjust_ = false;
  double re1_ = 0.0, re2_ = 0.0, rem_ = 0.0;
  double t_ = 0.0;
  double h_ = 0.0;
  double hz_ = 0.0;
  int nb_ = 1;
  int ng_ = 0;
  long restarts_ = 0;
  Vector y_, f_, ya_, da_;
  Vector ef1_, ef2_, ef3_;
  std::array<Vector, 6> yb_;  // YB(., 1..5): derivatives at the Runge-Kutta steps' starts
  Eigen::Matrix<double, N, 1> error_ = Eigen::Matrix<double, N, 1>::Zero();
};

}  // namespace sixdof
