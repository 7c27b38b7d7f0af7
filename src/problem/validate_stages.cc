// The cross-field checks of a staged problem (issue #13 item 4), called by CheckPowered, and
// the checks of each [[upper_stage]]'s [vehicle] and [aero]: the problem's own checks of those
// sections, run on a view of the problem with the stage's sections in place of its own.

#include <string>

#include "problem/validate_limits.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/value_text.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/vehicle/staging.h"

namespace sixdof::internal {
namespace {

std::string MotorPath(std::size_t k, const char* key) {
  return "motor[" + std::to_string(k + 1) + "]." + key;  // as the reader names the tables
}
std::string StagePath(std::size_t k, const char* key) {
  return "upper_stage[" + std::to_string(k + 1) + "]." + key;
}

/// Each motor's stage exists; ignition_time_s for the first stage, ignition_delay_s above.
bool CheckMotorStages(const ProblemSpec& spec, const FailFunction& fail) {
  const int stages = static_cast<int>(spec.upper_stages.size()) + 1;
  bool ok = true;
  for (std::size_t k = 0; k < spec.motors.size(); ++k) {
    const MotorSpec& m = spec.motors[k];
    const int stage = m.stage.value_or(1);
    if (stage > stages) {
      ok = false;
      fail(MotorPath(k, "stage"), std::to_string(stage),
           "a stage from 1 to " + std::to_string(stages) + " (the problem has " +
               std::to_string(stages - 1) + " [[upper_stage]] tables)");
    }
    if (stage > 1 && m.ignition_time_s != 0.0) {
      fail(MotorPath(k, "ignition_time_s"), FormatDouble(m.ignition_time_s),
           "left out for a motor of stage " + std::to_string(stage) +
               ": it ignites ignition_delay_s after separation " + std::to_string(stage - 1));
    }
    if (stage == 1 && m.ignition_delay_s) {
      fail(MotorPath(k, "ignition_delay_s"), FormatDouble(*m.ignition_delay_s),
           "left out for a first-stage motor (stage = 1 ignites at ignition_time_s; "
           "ignition_delay_s is for the motor of an upper stage)");
    }
  }
  return ok;
}

/// The separation times: after the initial time, increasing, not before the dropped stage's
/// motors burn out; a delay needs a motor to wait for.
void CheckSeparationTimes(const ProblemSpec& spec, const FailFunction& fail) {
  std::vector<SeparationRule<double>> rules;
  for (std::size_t k = 0; k < spec.upper_stages.size(); ++k) {
    const UpperStageSpec& s = spec.upper_stages[k];
    if (s.separation_time_s.has_value() == s.separation_delay_s.has_value()) {
      fail(StagePath(k, "separation_delay_s"),
           s.separation_delay_s ? FormatDouble(*s.separation_delay_s) : "",
           "exactly one of separation_time_s (s) and separation_delay_s (s after the burnout "
           "of the dropped stage's motors)");
      return;
    }
    rules.push_back({s.separation_time_s, s.separation_delay_s.value_or(0.0)});
  }
  std::vector<Motor<double>> motors;
  std::vector<int> stage;
  std::vector<double> delay;
  for (const MotorSpec& m : spec.motors) {
    Motor<double> motor;
    motor.curve = {m.time_s, m.thrust_n};
    motor.ignition_time_s = m.ignition_time_s;
    if (m.burn_time_s && !m.time_s.empty()) motor.time_scale = *m.burn_time_s / m.time_s.back();
    motors.push_back(std::move(motor));
    stage.push_back(m.stage.value_or(1));
    delay.push_back(m.ignition_delay_s.value_or(0.0));
  }
  const StageTimeline<double> timeline = ScheduleStages(rules, stage, delay, &motors);
  double before = spec.initial.time_s;
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const double t = timeline.separation_times_s[k];
    const bool timed = rules[k].time_s.has_value();
    const char* key = timed ? "separation_time_s" : "separation_delay_s";
    if (!timed && timeline.stage_without_motor == static_cast<int>(k) + 1) {
      fail(StagePath(k, key), FormatDouble(rules[k].delay_s),
           "separation_time_s: stage " + std::to_string(k + 1) +
               " has no motor whose burnout the delay could follow");
      return;
    }
    if (!(t > before)) {
      fail(StagePath(k, key), FormatDouble(timed ? t : rules[k].delay_s),
           "a separation after " + std::string(k == 0 ? "initial.time_s" : "the previous one") +
               " at " + FormatDouble(before) + " s (this one comes at " + FormatDouble(t) + " s)");
    }
    for (std::size_t i = 0; i < motors.size(); ++i) {
      if (stage[i] != static_cast<int>(k) + 1 || !(BurnoutTime(motors[i]) > t)) continue;
      fail(StagePath(k, key), FormatDouble(t),
           "a separation not before the burnout of motor[" + std::to_string(i + 1) + "] at " +
               FormatDouble(BurnoutTime(motors[i])) + " s (no hot staging)");
    }
    before = t;
  }
}

}  // namespace

void CheckStaging(const ProblemSpec& spec, const FailFunction& fail) {
  if (!CheckMotorStages(spec, fail) || spec.upper_stages.empty()) return;
  CheckSeparationTimes(spec, fail);
  const VehicleSpec* below = &spec.vehicle;
  for (std::size_t k = 0; k < spec.upper_stages.size(); ++k) {
    const VehicleSpec& v = spec.upper_stages[k].vehicle;
    if (!(v.mass_kg < below->mass_kg)) {
      fail(StagePath(k, "vehicle.mass_kg"), FormatDouble(v.mass_kg),
           "less than the structure of the stage below (" + FormatDouble(below->mass_kg) +
               " kg): a separation drops mass");
    }
    if (spec.dynamics.body_axes == "nonrolling" && v.inertia_y_kgm2 != v.inertia_z_kgm2) {
      fail(StagePath(k, "vehicle.inertia_z_kgm2"), FormatDouble(v.inertia_z_kgm2),
           "I_z = I_y for the non-rolling frame");
    }
    below = &v;
  }
}

void AppendUpperStageIssues(const ProblemSpec& spec, std::vector<InputIssue>* issues) {
  for (std::size_t k = 0; k < spec.upper_stages.size(); ++k) {
    const std::string prefix = StagePath(k, "");
    ProblemSpec view;
    view.source_file = spec.source_file;
    view.vehicle = spec.upper_stages[k].vehicle;
    view.aero = spec.upper_stages[k].aero;
    for (const auto& [path, line] : spec.source_lines) {
      if (path.starts_with(prefix)) view.source_lines[path.substr(prefix.size())] = line;
    }
    try {
      ValidateProblem(view);
    } catch (const InputError& e) {
      for (InputIssue issue : e.issues()) {
        std::string& path = issue.key_path;
        const std::size_t at = path.starts_with(kSetIssuePrefix) ? kSetIssuePrefix.size() : 0;
        if (path.compare(at, 8, "vehicle.") != 0 && path.compare(at, 5, "aero.") != 0) continue;
        path.insert(at, prefix);
        issues->push_back(std::move(issue));
      }
    }
  }
}

}  // namespace sixdof::internal
