#pragma once
// The timeline of a staged vehicle (issue #13 item 4): when each separation happens and when
// each upper stage's motors ignite. Stage 1 is the launch vehicle; separation k drops stage k
// (its structure and its motors) and stage k + 1 flies on. Separation k happens at a given
// time, or a delay after the burnout of the last motor of stage k (all of them time-driven,
// so the times are known before the flight, and carry derivatives with respect to burn
// times, ignition times and delays). A motor of stage k > 1 ignites ignition_delay after
// separation k - 1; a first-stage motor at its own ignition time.

#include <optional>
#include <vector>

#include "sixdof/vehicle/motor.h"

namespace sixdof {

/// Separation k (1-based): at time_s, or delay_s after the burnout of stage k's last motor.
template <typename T>
struct SeparationRule {
  std::optional<T> time_s;
  T delay_s = T(0.0);
};

template <typename T>
struct StageTimeline {
  std::vector<T> separation_times_s;  ///< one per rule, in order
  /// The dropped stage of a delay rule has no motor (k), else -1: no burnout to wait for.
  int stage_without_motor = -1;
};

/// The separation times; sets the ignition time of every motor of a stage k > 1 to separation
/// k - 1 plus its ignition_delay_s. motor_stage[i] (1-based) and ignition_delay_s[i] belong
/// to motors[i].
template <typename T>
StageTimeline<T> ScheduleStages(const std::vector<SeparationRule<T>>& rules,
                                const std::vector<int>& motor_stage,
                                const std::vector<T>& ignition_delay_s,
                                std::vector<Motor<T>>* motors);

}  // namespace sixdof
