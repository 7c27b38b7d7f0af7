#include "sixdof/vehicle/staging.h"

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
StageTimeline<T> ScheduleStages(const std::vector<SeparationRule<T>>& rules,
                                const std::vector<int>& motor_stage,
                                const std::vector<T>& ignition_delay_s,
                                std::vector<Motor<T>>* motors) {
  StageTimeline<T> timeline;
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const int dropped = static_cast<int>(k) + 1;
    // Stage `dropped`'s motors ignite at separation k - 1 (known by now) plus their delay.
    std::optional<T> last_burnout;
    for (std::size_t i = 0; i < motors->size(); ++i) {
      if (motor_stage[i] != dropped) continue;
      Motor<T>& motor = (*motors)[i];
      if (dropped > 1) motor.ignition_time_s = timeline.separation_times_s[k - 1] + ignition_delay_s[i];
      const T burnout = BurnoutTime(motor);
      if (!last_burnout || Value(burnout) > Value(*last_burnout)) last_burnout = burnout;
    }
    if (rules[k].time_s) {
      timeline.separation_times_s.push_back(*rules[k].time_s);
    } else if (last_burnout) {
      timeline.separation_times_s.push_back(*last_burnout + rules[k].delay_s);
    } else {
      if (timeline.stage_without_motor < 0) timeline.stage_without_motor = dropped;
      timeline.separation_times_s.push_back(rules[k].delay_s);
    }
  }
  // The last stage's motors.
  const int last = static_cast<int>(rules.size()) + 1;
  for (std::size_t i = 0; i < motors->size(); ++i) {
    if (motor_stage[i] == last && last > 1) {
      (*motors)[i].ignition_time_s = timeline.separation_times_s[last - 2] + ignition_delay_s[i];
    }
  }
  return timeline;
}

template StageTimeline<double> ScheduleStages<double>(const std::vector<SeparationRule<double>>&,
                                                      const std::vector<int>&,
                                                      const std::vector<double>&,
                                                      std::vector<Motor<double>>*);
template StageTimeline<Jet> ScheduleStages<Jet>(const std::vector<SeparationRule<Jet>>&,
                                                const std::vector<int>&, const std::vector<Jet>&,
                                                std::vector<Motor<Jet>>*);

}  // namespace sixdof
