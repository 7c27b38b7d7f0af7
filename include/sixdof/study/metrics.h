#pragma once
// Trajectory metrics of every study (optimization, identification, Monte Carlo): scalars
// computed from one simulated trajectory on the scalar T, so that a Jet simulation gives their
// derivatives with respect to the study's parameters.
//
// A metric is a reduction of a signal over a window of the sampled trajectory:
//   "<reduce>:<signal>"  reduce: max, min, final, initial, mean, integral, integral_square;
//                        signal: any trajectory.csv column (time_s, altitude_m, mach,
//                        total_aoa_deg, p_radps, ...) or a derived signal:
//                          amplification      alpha_bar / local non-rolling trim angle
//                                             (analysis/linear_aero.h, at the sample's Mach)
//                          trim_angle_deg     the local non-rolling trim angle |C_m0/C_m_alpha|
//                          steady_spin_radps  quasi-steady spin -(C_l_delta delta + C_l0) /
//                                             C_lp * 2 V_A / d at the sample's Mach and airspeed
// and the named metrics (aliases and trajectory-level quantities):
//   peak_total_aoa_deg = max:total_aoa_deg        resonance_amplification = max:amplification
//   integral_total_aoa_squared = integral_square:total_aoa_deg (deg^2 s)
//   apogee_m = max:altitude_m                     flight_time_s = last time - first time
//   impact_latitude_deg = final:latitude_deg      impact_longitude_deg = final:longitude_deg
//   final_spin_radps = final:p_radps              peak_spin_radps = max:p_radps
//   steady_spin_radps = initial:steady_spin_radps (at the window start: the launch by default)
//   range_m       great-circle distance from the first to the last sample on a sphere of
//                 radius R_E (the sphere's radius, or the WGS-84 semi-major axis: the
//                 convention of the report's eqs 29-30; ~0.3 % from the ellipsoidal geodesic;
//                 environment/great_circle.h, as trajectory.csv's ground_range_m)
//   downrange_m, crossrange_m   range_m resolved along / to the right of the launch azimuth
//                 (the initial sample's azimuth_deg); trajectory.csv's columns of the same
//                 names are the tangent-plane ones (simulation/launch_frame.h), as metrics
//                 final:downrange_m, final:crossrange_m
//   impact_north_m, impact_east_m   range_m resolved along local north / east at the launch
//                 point (the great-circle bearing from the first to the last sample): the
//                 azimuthal equidistant plane of the launch site, where the Monte Carlo draws
//                 its dispersion ellipses
//
// Windows: samples with start_time_s <= t <= end_time_s and min_altitude_m <= h <=
// max_altitude_m (each optional). "final"/"initial" are the last/first sample in the window.
// A time window selects a fixed set of samples (the output grid does not move with the
// design); an altitude window's set changes with the design, so its metrics jump where a
// sample enters or leaves it.
//
// Maxima (and minima, as maxima of -signal) and their smooth forms. The samples come from the
// integrator's dense output every [output] every_s (the metric's resolution). The signal is
// interpolated by the C1 cubic Hermite spline through the samples, with three-point slopes;
// its local maxima are located by root finding of the spline's derivative (a quadratic per
// interval), in double, and the spline is evaluated there in T: by the envelope theorem the
// derivative of a local maximum is the partial derivative of the spline at the fixed t*, so
// each local peak is a C1 function of the design.
//   smoothing = "none"     the largest local maximum (or window end value): exact to the
//                          interpolation's resolution; continuous, but its gradient jumps
//                          where the global maximum moves from one oscillation peak to another.
//   smoothing = "softmax"  (default for gradient solvers) log-sum-exp over the spline at four
//                          evenly spaced points per sample interval (values y_j at fixed
//                          fractions of the intervals, so each is a smooth function of the
//                          design): M + w ln sum_j exp((y_j - M) / w), M = max_j y_j, with the
//                          width w = c P, c = smoothing_width (relative, default 0.003) and P
//                          the 16-norm (sum_j |y_j|^16)^(1/16): a smooth measure of the peaks'
//                          size (>= the max, ~ max N^(1/16) for N points near it), so that w
//                          scales with the signal as the design changes; points far below
//                          the max add nothing, so a sample entering or leaving the window
//                          with the flight time changes nothing visible. Smooth everywhere, also where the maximum moves from one
//                          oscillation peak to another; max <= softmax <= max + w ln(number of
//                          points within a few w of the max): about 1 % above the max with the
//                          default c for an oscillating alpha_bar (measured in metrics_test). (A
//                          log-sum-exp over the local maxima alone jumps where a shoulder of
//                          the signal turns into a new local maximum.) Free of sample-grid
//                          ripple when the sample spacing is below ~4 sqrt(w / |y''|) at the
//                          peak: for an oscillation of frequency omega, every_s < ~0.4 / omega.
//   smoothing = "pnorm"    (sum_i c_i |y_i|^p / sum_i c_i)^(1/p) over the window's samples
//                          with trapezoidal weights c_i, p = `p` (default 16): smooth in every
//                          sample, but a mean, not the peak: below the max by a factor ~
//                          (fraction of the window near the peak)^(1/p).
// mean, integral and integral_square use the trapezoidal rule on the samples in the window.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

enum class MetricReduce {
  kMax, kMin, kFinal, kInitial, kMean, kIntegral, kIntegralSquare,
  kFlightTime, kRange, kDownrange, kCrossrange, kNorth, kEast,
};

enum class PeakSmoothing { kNone, kSoftmax, kPNorm };

struct MetricSpec {
  std::string name;    ///< as written: "peak_total_aoa_deg", "max:mach"
  std::string signal;  ///< "total_aoa_deg", ...; empty for flight time and ranges
  MetricReduce reduce = MetricReduce::kMax;
  std::optional<double> start_time_s;
  std::optional<double> end_time_s;
  std::optional<double> min_altitude_m;
  std::optional<double> max_altitude_m;
  PeakSmoothing smoothing = PeakSmoothing::kNone;
  double smoothing_width = 0.003;  ///< softmax: relative width c (w = c P)
  double p = 16.0;                ///< pnorm exponent
};

/// The metric of a name ("peak_total_aoa_deg", "max:mach"); std::nullopt when unknown, with
/// what would have been accepted in *expected.
std::optional<MetricSpec> ParseMetricName(std::string_view name, std::string* expected);

/// Named metrics, for messages and documentation.
const std::vector<std::string_view>& NamedMetrics();

const char* ToString(PeakSmoothing smoothing);

/// Whether the metric needs a configurational asymmetry (amplification, trim angle).
bool NeedsTrim(const MetricSpec& metric);

/// Values of `metrics` for one trajectory (every signal computed once per sample). A metric
/// whose window holds no sample is NaN (the caller reports it as a failed evaluation).
template <typename T>
std::vector<T> EvaluateMetrics(const std::vector<MetricSpec>& metrics, const Model<T>& model,
                               const SimulationResult<T>& result);

/// The largest local maximum of the cubic Hermite interpolant of (t_i, y_i) over the whole
/// series, and where it is (double; for reports).
struct PeakLocation {
  double value = 0.0;
  double time_s = 0.0;
};
PeakLocation FindPeak(const std::vector<double>& t, const std::vector<double>& y);

/// The samples of one signal (double), for reports and tests.
std::vector<double> SignalSeries(std::string_view signal, const Model<double>& model,
                                 const SimulationResult<double>& result);

}  // namespace sixdof
