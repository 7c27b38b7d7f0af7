#pragma once
// A ready-to-run simulation: model, initial state and the driver's options. Built from a
// problem file by problem/build_scenario.h, or directly by library users and tests.

#include <functional>
#include <optional>
#include <vector>

#include "sixdof/dynamics/state.h"
#include "sixdof/dynamics/vehicle_model.h"

namespace sixdof {

enum class IntegratorMethod {
  kDopri5,  ///< Dormand-Prince 5(4), error control, 4th-order dense output (default)
  kRk4,     ///< classical Runge-Kutta, fixed step; cubic Hermite dense output
  kFnol3,   ///< the report's FNOL-3 (simulation/fnol3.h); cubic Hermite dense output
  kDop853,  ///< Dormand-Prince 8(5,3), error control, 7th-order dense output
};

struct IntegratorOptions {
  IntegratorMethod method = IntegratorMethod::kDopri5;
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;
  double initial_step_s = 0.0;  ///< 0: Hairer's automatic choice
  double max_step_s = 0.0;      ///< 0: unlimited
  double min_step_s = 1e-12;    ///< smaller needed step -> status kStepUnderflow
  double fixed_step_s = 0.01;   ///< kRk4
  long max_steps = 10000000;    ///< step guard -> status kMaxSteps
  bool orthogonality_correction = true;  ///< TERM's correction of [l_B] after every step
  /// SIGINT/SIGTERM (core/interrupt.h) end the run at the next step with status kInterrupted
  /// (the CLI's run and deck); off inside studies, which stop between evaluations instead.
  bool stop_on_interrupt = false;
  /// > 0: a run whose wall time exceeds this stops with status kTimeLimit (a guard against a
  /// problem that would run for hours; problem files get the input policy's max_run_time_s).
  double max_wall_time_s = 0.0;
  /// Set: called with the time reached and the steps taken once the run has lasted
  /// progress_every_s of wall time, then every progress_every_s (a short run: never); the
  /// CLI's progress line of `sixdof run`. Not called from studies' evaluations.
  std::function<void(double t_s, long steps)> progress;
  double progress_every_s = 1.0;
  int orthogonality_iterations = 3;
  // kFnol3 (simulation/fnol3.h); its initial step G (ENE = 0: every step) is fixed_step_s.
  int fnol3_mode = 2;                ///< J = KY(3): 1 Runge-Kutta, 2 then Adams-Moulton, 3 no adjustment
  double fnol3_ene = 0.0;            ///< ENE = Y(206): 0 constant step, else band [1e-ENE-3, 1e-ENE]
  double fnol3_error_control = -1.0; ///< ERROR = Y(205): < 0 absolute, 0 relative, > 0 mixed
  double fnol3_length_unit_m = 1.0;  ///< unit of position/velocity errors (0.3048: the report's ft)
};

struct OutputOptions {
  double every_s = 0.1;  ///< samples at t0 + k every_s from the dense output; <= 0: none
  int every_steps = 0;   ///< > 0: a sample at the end of every N-th accepted step instead
  /// Extra sample times (s, sorted ascending), emitted from the dense output in time order
  /// together with the regular samples, each with exactly this time (the fit's observation
  /// times). Times <= t0 are covered by the initial sample; times after the end are dropped.
  std::vector<double> times_s;
};

/// The report's termination conditions (TERM): t = t_t, h = h_t while descending,
/// alpha_bar = alpha_bar_t while increasing. Each is located on the dense output.
struct TerminationOptions {
  double time_s = 0.0;
  std::optional<double> altitude_m;
  std::optional<double> total_aoa_rad;
};

template <typename T>
struct Scenario {
  Model<T> model;
  T initial_time_s = T(0.0);
  StateVector<T> initial_state;
  IntegratorOptions integrator;
  OutputOptions output;
  TerminationOptions termination;
};

}  // namespace sixdof
