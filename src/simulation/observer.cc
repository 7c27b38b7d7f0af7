#include "simulation/observer.h"

#include <algorithm>
#include <cmath>

#include "sixdof/core/scalar.h"

namespace sixdof {

template <typename T>
Observer<T>::Observer(const OutputOptions& options, double t0,
                      std::vector<TrajectorySample<T>>* samples)
    : options_(options), t0_(t0), samples_(samples) {}

template <typename T>
void Observer<T>::Start(double t, const StateVector<T>& y, double h, double t_end) {
  const std::vector<double>& times = options_.times_s;
  double expected = 2.0 + static_cast<double>(times.size());  // initial, final, requested
  if (options_.every_steps <= 0 && options_.every_s > 0.0 && t_end > t) {
    expected += (t_end - t) / options_.every_s;
  }
  samples_->reserve(samples_->size() +
                    static_cast<std::size_t>(std::min(expected, double{kReservedSamples})));
  Add(t, y, h);
  while (next_time_ < times.size() && times[next_time_] <= t) ++next_time_;
}

template <typename T>
double Observer<T>::SampleOffset(long k) const {
  const double dt = options_.every_s;
  const double n = std::round(1.0 / dt);
  if (n >= 1.0 && std::abs(n * dt - 1.0) < 1e-12) return static_cast<double>(k) / n;
  return static_cast<double>(k) * dt;
}

template <typename T>
void Observer<T>::Emit(const DenseSegment<T, kStateSize>& seg, double t_stop,
                       const StateVector<T>& y_stop, double h, bool include_stop) {
  const double eps = 1e-12 * std::max(1.0, std::abs(t_stop));
  const std::vector<double>& extra = options_.times_s;  // merged in time order
  const bool regular = options_.every_steps <= 0 && options_.every_s > 0.0;
  for (;;) {
    const double t_regular = regular ? t0_ + SampleOffset(next_sample_) : HUGE_VAL;
    const bool use_extra = next_time_ < extra.size() && extra[next_time_] < t_regular;
    const double t_k = use_extra ? extra[next_time_] : t_regular;
    if (t_k > t_stop + eps) break;
    if (std::abs(t_k - t_stop) <= eps) {
      if (!include_stop) break;
      Add(t_k, y_stop, h);
    } else {
      Add(t_k, seg.Evaluate(t_k), h);
    }
    if (use_extra) {
      ++next_time_;
    } else {
      ++next_sample_;
    }
  }
}

template <typename T>
void Observer<T>::AfterStep(long steps, bool final, double t, const StateVector<T>& y,
                            double h) {
  if (options_.every_steps > 0 && (steps % options_.every_steps == 0 || final)) Add(t, y, h);
}

template <typename T>
void Observer<T>::AtFinalTime(double t_end, const StateVector<T>& y, double h) {
  if (Value(samples_->back().time_s) < t_end) Add(t_end, y, h);
}

template class Observer<double>;
template class Observer<Jet>;

}  // namespace sixdof
