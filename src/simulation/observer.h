#pragma once
// Sampling of a run (the driver's observer): the initial state; regular samples at
// t0 + k every_s from each step's dense output, merged in time order with the requested times
// output.times_s (the fit's measurement times), or a sample at the end of every N-th committed
// step (output.every_steps, the deck listing's KY(9)); the final state. Samples keep exactly
// the requested times; a sample time at a step's end takes that end state.

#include <cstddef>
#include <vector>

#include "sixdof/simulation/scenario.h"
#include "sixdof/simulation/simulation_result.h"
#include "simulation/dense_segment.h"

namespace sixdof {

template <typename T>
class Observer {
 public:
  /// Appends to *samples; t0 is the initial time of the regular sample grid.
  Observer(const OutputOptions& options, double t0, std::vector<TrajectorySample<T>>* samples);

  /// The initial sample; requested times at or before t are covered by it. Reserves room for
  /// the samples asked for up to t_end (at most kReservedSamples): a growing vector of Jet
  /// samples (0.8 kB each) was reallocated, copied and page-faulted again and again.
  void Start(double t, const StateVector<T>& y, double h, double t_end);

  static constexpr std::size_t kReservedSamples = std::size_t{1} << 15;

  /// A sample at exactly (t, y); h is the step in use.
  void Add(double t, const StateVector<T>& y, double h) {
    samples_->push_back({T(t), y, h, stage_});
  }
  /// The final sample at a terminal event, its time carrying derivatives (T).
  void AddAtEvent(const T& t, const StateVector<T>& y, double h) {
    samples_->push_back({t, y, h, stage_});
  }
  /// The flying stage's index, recorded with every later sample (the driver sets it at the
  /// start and after each switch).
  void set_stage(int stage) { stage_ = stage; }

  /// The regular and requested samples in (seg.t0, t_stop] in time order, from the segment;
  /// y_stop is the state at t_stop. include_stop = false: in (seg.t0, t_stop) only (a terminal
  /// event at t_stop, whose state is added by the caller).
  void Emit(const DenseSegment<T, kStateSize>& seg, double t_stop, const StateVector<T>& y_stop,
            double h, bool include_stop = true);

  /// After committed step number `steps` (ending at t, y): the every-N-steps sample, also at
  /// the final step.
  void AfterStep(long steps, bool final, double t, const StateVector<T>& y, double h);

  /// At the final time: a sample at t_end unless the last one is there.
  void AtFinalTime(double t_end, const StateVector<T>& y, double h);

  /// k-th sample time after t0: k / n when every_s = 1/n for an integer n (so 0.7 prints as
  /// 0.7, not 0.7000000000000001), else k every_s.
  double SampleOffset(long k) const;

 private:
  const OutputOptions& options_;
  double t0_;
  std::vector<TrajectorySample<T>>* samples_;
  long next_sample_ = 1;       ///< next k of the regular grid
  std::size_t next_time_ = 0;  ///< next entry of options_.times_s
  int stage_ = 0;
};

}  // namespace sixdof
