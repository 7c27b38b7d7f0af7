#include "simulation/driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>
#include <string>
#include <utility>

#include "sixdof/core/interrupt.h"
#include "sixdof/core/scalar.h"
#include "simulation/brent_termination.h"
#include "simulation/event_set.h"
#include "simulation/events.h"
#include "simulation/fnol3_listing_stepper.h"
#include "simulation/observer.h"
#include "simulation/one_step_stepper.h"
#include "simulation/right_hand_side.h"
#include "simulation/run_context.h"
#include "simulation/secant_termination.h"
#include "simulation/stepper.h"
#include "sixdof/input/value_text.h"
#include "dynamics/powered_dynamics.h"

namespace sixdof {
namespace {

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
class Driver {
 public:
  explicit Driver(const Scenario<T>& s)
      : s_(s),
        rhs_(s.model, &result_.stats.rhs_evaluations),
        events_(s),
        observer_(s.output, Value(s.initial_time_s), &result_.samples),
        stepper_(s.integrator, rhs_),
        termination_(s.integrator),
        run_{s.model, rhs_, observer_, result_} {}

  SimulationResult<T> Run();

 private:
  enum class Next { kContinue, kCut, kEnded };

  /// The initial point: false when it is not finite (the run has ended).
  bool Start();
  /// Reads the clock every 256 passes: makes the progress report when one is due, and returns
  /// whether the wall-time guard is exceeded.
  bool ReadClock() {
    const IntegratorOptions& o = s_.integrator;
    if ((o.max_wall_time_s <= 0.0 && !o.progress) || (++passes_ & 255u) != 0) return false;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    if (o.progress && elapsed >= next_progress_s_) {  // IntegratorOptions::progress
      next_progress_s_ = elapsed + o.progress_every_s;
      o.progress(Value(stepper_.t()), result_.stats.steps);
    }
    return o.max_wall_time_s > 0.0 && elapsed > o.max_wall_time_s;
  }
  /// One committed step (see driver.h).
  Next Process(const StepView<T>& step);
  /// The derivatives of the state across a switch at (t, *y) whose right-hand side jumps
  /// from f_before to the new phase's f+ (the saltation matrix of a state-dependent switch):
  /// dy+/dp = dy-/dp + (f_before - f+) dt_s/dp, dt_s/dp = -(dg/dp) / (dg/dt), with dg/dp the
  /// derivative part of g on the state and dg/dt by central differences along f_before.
  /// Derivative parts only: the values are unchanged.
  void ApplySaltation(const EventFunction& g, double t, const StateVector<T>& f_before,
                      StateVector<T>* y);
  /// A time event at t_s(p) where the right-hand side jumps in time (thrust at an ignition or
  /// a burnout whose curve does not start or end at 0): dy+/dp = dy-/dp + (f- - f+) dt_s/dp,
  /// f-+ the right-hand side 1e-9 (1 + |t|) s before and after the event.
  void ApplyTimeSaltation(double t, const std::vector<double>& dts_dp, StateVector<T>* y);
  /// A stage separation at (t, *y) from stage index `below` to the phase's stage: the state
  /// moves to the new CG (dynamics SeparationState, G). For Jet the separation time t_s(p)
  /// carries derivatives (burn times, delays): dy+/dp = G (dy-/dp + f- dt_s/dp) + dG/dp -
  /// f+ dt_s/dp, the saltation of a time event with a reset map (f_before = f-; nullptr for
  /// double). False when the vehicle is still on its launcher (the run has ended).
  bool Separate(int below, double t, const StateVector<T>* f_before, StateVector<T>* y);
  void Fail(SimulationStatus status, const std::string& message, double t,
            const StateVector<T>& y, double h) {
    EndWithFailure(status, message, &result_);
    observer_.Add(t, y, h);
  }

  SimulationResult<T> result_;  // first: the members below point into it
  const Scenario<T>& s_;
  RightHandSide<T> rhs_;
  EventSet<T> events_;
  Observer<T> observer_;
  StepperT stepper_;
  Termination termination_;
  RunContext<T> run_;
  StateVector<T> y_cut_;  ///< the state where a switching event cut the step
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  unsigned passes_ = 0;
  double next_progress_s_ = s_.integrator.progress_every_s;  ///< wall time of the next report
};

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
bool Driver<T, StepperT, Termination>::Start() {
  const double t0 = Value(s_.initial_time_s);
  const StateVector<T>& y0 = s_.initial_state;
  StateVector<T> f0 = rhs_(t0, y0);
  if (!AllFinite(y0) || !AllFinite(f0)) {
    Fail(SimulationStatus::kNonFiniteState, "initial state or its derivative is not finite", t0,
         y0, 0.0);
    return false;
  }
  if (events_.Start(t0, y0, &rhs_.phase)) f0 = rhs_(t0, y0);  // in the initial phase
  observer_.set_stage(rhs_.phase.stage);
  stepper_.Start(t0, y0, f0, s_.termination.time_s);
  observer_.Start(t0, y0, stepper_.h(), s_.termination.time_s);
  return true;
}

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
SimulationResult<T> Driver<T, StepperT, Termination>::Run() {
  if (!Start()) return std::move(result_);
  const long max_steps = s_.integrator.max_steps;
  for (;;) {
    if (result_.stats.steps >= max_steps) {
      Fail(SimulationStatus::kMaxSteps,
           "step guard of " + std::to_string(max_steps) + " steps reached at t = " +
               FormatDouble(stepper_.t()) + " s",
           stepper_.t(), stepper_.y(), stepper_.h());
      return std::move(result_);
    }
    if (ReadClock()) {
      Fail(SimulationStatus::kTimeLimit,
           "the run took more than integrator wall-time limit " +
               FormatDouble(s_.integrator.max_wall_time_s) + " s (--max-run-time) at t = " +
               FormatDouble(stepper_.t()) + " s",
           stepper_.t(), stepper_.y(), stepper_.h());
      return std::move(result_);
    }
    if (s_.integrator.stop_on_interrupt && InterruptRequested()) {
      Fail(SimulationStatus::kInterrupted,
           "interrupted (signal " + std::to_string(InterruptSignal()) + ") at t = " +
               FormatDouble(stepper_.t()) + " s",
           stepper_.t(), stepper_.y(), stepper_.h());
      return std::move(result_);
    }
    const StepKind kind = stepper_.Advance(s_.termination.time_s);
    if (kind == StepKind::kRejected) {
      ++result_.stats.rejected_steps;
      continue;
    }
    if (kind == StepKind::kFailed) {
      Fail(stepper_.failure().status, stepper_.failure().message, stepper_.t(), stepper_.y(),
           stepper_.h());
      return std::move(result_);
    }
    Next next = Next::kContinue;
    for (int i = 0; i < stepper_.pieces() && next == Next::kContinue; ++i) {
      next = Process(stepper_.piece(i));  // a cut discards the rest of FNOL-3's pair
    }
    if (next == Next::kEnded) return std::move(result_);
    if (next == Next::kContinue) stepper_.Continue();
  }
}

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
typename Driver<T, StepperT, Termination>::Next Driver<T, StepperT, Termination>::Process(
    const StepView<T>& step) {
  CountStep(step.h, &result_.stats);
  if (!AllFinite(*step.y1) || !AllFinite(*step.f1)) {
    Fail(SimulationStatus::kNonFiniteState,
         "state became non-finite at t = " + FormatDouble(step.t1) + " s", step.t0, *step.y0,
         step.h);
    return Next::kEnded;
  }
  double t_switch = step.t1;
  const int switching = events_.LocateSwitch(step, &t_switch);
  const bool cut = switching >= 0;
  if (cut) y_cut_ = step.dense->Evaluate(t_switch);
  const double t_stop = cut ? t_switch : step.t1;
  const StateVector<T>& y_stop = cut ? y_cut_ : *step.y1;

  events_.EndStep(t_stop, y_stop);
  const TerminalHit hit = termination_.Detect(events_, step, t_stop);
  if (hit.index >= 0) {
    termination_.Finish(hit, step, t_stop, y_stop, stepper_, events_, run_);
    return Next::kEnded;
  }
  observer_.Emit(*step.dense, t_stop, y_stop, step.h);
  observer_.AfterStep(result_.stats.steps, step.final, t_stop, y_stop, step.h);
  if (cut) {
    if (!events_.SwitchName(switching).empty()) {
      result_.events.push_back({events_.SwitchName(switching), t_stop, y_stop, rhs_.phase.stage});
    }
    const int stage = rhs_.phase.stage;
    if constexpr (std::is_same_v<T, double>) {
      events_.Switch(switching, &rhs_.phase);
      if (rhs_.phase.stage != stage && !Separate(stage, t_stop, nullptr, &y_cut_)) {
        return Next::kEnded;
      }
    } else {
      const StateVector<T> f_before = rhs_(t_stop, y_cut_);
      events_.Switch(switching, &rhs_.phase);
      const std::vector<double>& dts_dp = events_.SwitchTimeDerivative(switching);
      if (rhs_.phase.stage != stage) {
        if (!Separate(stage, t_stop, &f_before, &y_cut_)) return Next::kEnded;
      } else if (!dts_dp.empty()) {
        ApplyTimeSaltation(t_stop, dts_dp, &y_cut_);
      } else {
        ApplySaltation(events_.SwitchFunction(switching), t_stop, f_before, &y_cut_);
      }
    }
    observer_.set_stage(rhs_.phase.stage);
    stepper_.Restart(t_stop, y_cut_, rhs_(t_stop, y_cut_));
    return Next::kCut;
  }
  if (step.final) {
    observer_.AtFinalTime(s_.termination.time_s, *step.y1, step.h);
    result_.status = SimulationStatus::kCompleted;
    result_.reason = TerminationReason::kFinalTime;
    return Next::kEnded;
  }
  return Next::kContinue;
}

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
void Driver<T, StepperT, Termination>::ApplySaltation(const EventFunction& g, double t,
                                                      const StateVector<T>& f_before,
                                                      StateVector<T>* y) {
  const StateVector<T> f_after = rhs_(t, *y);
  const T g_jet = EvaluateEvent(g, s_.model, t, *y);
  StateVector<double> y_value, f_value;
  for (int i = 0; i < kStateSize; ++i) {
    y_value(i) = Value((*y)(i));
    f_value(i) = Value(f_before(i));
  }
  const double delta = 1e-6 * std::max(1.0, std::abs(t));
  const auto g_at = [&](double sign) {
    StateVector<T> shifted = *y;
    for (int i = 0; i < kStateSize; ++i) shifted(i) = T(y_value(i) + sign * delta * f_value(i));
    return Value(EvaluateEvent(g, s_.model, t + sign * delta, shifted));
  };
  const double g_dot = (g_at(1.0) - g_at(-1.0)) / (2.0 * delta);
  if (!(std::abs(g_dot) > 1e-300)) return;  // a tangential crossing: no defined switch time
  const auto dts_dp = -g_jet.v / g_dot;
  for (int i = 0; i < kStateSize; ++i) {
    (*y)(i).v += (Value(f_before(i)) - Value(f_after(i))) * dts_dp;
  }
}

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
void Driver<T, StepperT, Termination>::ApplyTimeSaltation(double t,
                                                          const std::vector<double>& dts_dp,
                                                          StateVector<T>* y) {
  if constexpr (!std::is_same_v<T, double>) {
    const double delta = 1e-9 * (1.0 + std::abs(t));
    const StateVector<T> f_minus = rhs_(t - delta, *y), f_plus = rhs_(t + delta, *y);
    for (int i = 0; i < kStateSize; ++i) {
      const double jump = Value(f_minus(i)) - Value(f_plus(i));
      for (std::size_t k = 0; k < dts_dp.size(); ++k) (*y)(i).v(k) += jump * dts_dp[k];
    }
  }
}

template <typename T, typename StepperT, typename Termination>
  requires Stepper<StepperT, T>
bool Driver<T, StepperT, Termination>::Separate(int below, double t,
                                                const StateVector<T>* f_before,
                                                StateVector<T>* y) {
  if (rhs_.phase.constraint != Constraint::kFree) {
    Fail(SimulationStatus::kSeparationOnLauncher,
         "separation " + std::to_string(rhs_.phase.stage) + " at t = " + FormatDouble(t) +
             " s, before the vehicle left its launcher",
         t, *y, stepper_.h());
    return false;
  }
  const Model<T>& model = s_.model;
  const T& t_s = model.separation_times_s[static_cast<std::size_t>(rhs_.phase.stage - 1)];
  if constexpr (!std::is_same_v<T, double>) {
    for (int i = 0; i < kStateSize; ++i) (*y)(i).v += Value((*f_before)(i)) * t_s.v;
  }
  *y = SeparationState(model.Stage(below), model.Stage(rhs_.phase.stage), t_s, *y);
  if constexpr (!std::is_same_v<T, double>) {
    const StateVector<T> f_after = rhs_(t, *y);
    for (int i = 0; i < kStateSize; ++i) (*y)(i).v -= Value(f_after(i)) * t_s.v;
  }
  return true;
}

}  // namespace

template <typename T, typename StepperT, typename Termination>
SimulationResult<T> RunDriver(const Scenario<T>& scenario) {
  Driver<T, StepperT, Termination> driver(scenario);
  return driver.Run();
}

template SimulationResult<double> RunDriver<double, Dopri5Stepper<double>,
                                            BrentTermination<double>>(const Scenario<double>&);
template SimulationResult<Jet> RunDriver<Jet, Dopri5Stepper<Jet>, BrentTermination<Jet>>(
    const Scenario<Jet>&);
template SimulationResult<double> RunDriver<double, Dop853Stepper<double>,
                                            BrentTermination<double>>(const Scenario<double>&);
template SimulationResult<Jet> RunDriver<Jet, Dop853Stepper<Jet>, BrentTermination<Jet>>(
    const Scenario<Jet>&);
template SimulationResult<double> RunDriver<double, Rk4Stepper<double>,
                                            BrentTermination<double>>(const Scenario<double>&);
template SimulationResult<Jet> RunDriver<Jet, Rk4Stepper<Jet>, BrentTermination<Jet>>(
    const Scenario<Jet>&);
template SimulationResult<double> RunDriver<double, Fnol3ListingStepper<double>,
                                            SecantTermination<double>>(const Scenario<double>&);
template SimulationResult<Jet> RunDriver<Jet, Fnol3ListingStepper<Jet>, SecantTermination<Jet>>(
    const Scenario<Jet>&);

}  // namespace sixdof
