#include "sixdof/study/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "sixdof/analysis/linear_aero.h"
#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/flight_condition.h"
#include "sixdof/environment/great_circle.h"
#include "sixdof/simulation/output_row.h"
#include "study/hermite_peaks.h"

namespace sixdof {
namespace {

/// Points per sample interval of the softmax's log-sum-exp (metrics.h).
constexpr int kSoftmaxPointsPerInterval = 4;

struct NamedMetric {
  std::string_view name;
  std::string_view signal;
  MetricReduce reduce;
};

/// The reductions that measure along the ground from the launch point (first sample).
bool IsGroundDistance(MetricReduce r) {
  return r >= MetricReduce::kRange && r <= MetricReduce::kEast;  // the last five, in order
}

const std::vector<NamedMetric>& NamedMetricTable() {
  static const std::vector<NamedMetric> table = {
      {"peak_total_aoa_deg", "total_aoa_deg", MetricReduce::kMax},
      {"resonance_amplification", "amplification", MetricReduce::kMax},
      {"integral_total_aoa_squared", "total_aoa_deg", MetricReduce::kIntegralSquare},
      {"apogee_m", "altitude_m", MetricReduce::kMax},
      {"flight_time_s", "", MetricReduce::kFlightTime},
      {"range_m", "", MetricReduce::kRange},
      {"downrange_m", "", MetricReduce::kDownrange},
      {"crossrange_m", "", MetricReduce::kCrossrange},
      {"impact_north_m", "", MetricReduce::kNorth},
      {"impact_east_m", "", MetricReduce::kEast},
      {"impact_latitude_deg", "latitude_deg", MetricReduce::kFinal},
      {"impact_longitude_deg", "longitude_deg", MetricReduce::kFinal},
      {"final_spin_radps", "p_radps", MetricReduce::kFinal},
      {"peak_spin_radps", "p_radps", MetricReduce::kMax},
      {"steady_spin_radps", "steady_spin_radps", MetricReduce::kInitial},
  };
  return table;
}

const std::vector<std::pair<std::string_view, MetricReduce>>& Reducers() {
  static const std::vector<std::pair<std::string_view, MetricReduce>> reducers = {
      {"max", MetricReduce::kMax},           {"min", MetricReduce::kMin},
      {"final", MetricReduce::kFinal},       {"initial", MetricReduce::kInitial},
      {"mean", MetricReduce::kMean},         {"integral", MetricReduce::kIntegral},
      {"integral_square", MetricReduce::kIntegralSquare}};
  return reducers;
}

const std::vector<std::string_view>& DerivedSignals() {
  static const std::vector<std::string_view> names = {"amplification", "trim_angle_deg",
                                                      "steady_spin_radps"};
  return names;
}

bool IsKnownSignal(std::string_view signal) {
  const auto& derived = DerivedSignals();
  return FindOutputColumn(signal) >= 0 ||
         std::find(derived.begin(), derived.end(), signal) != derived.end();
}

// ---------------------------------------------------------------------------------------
// Signals.

/// Columns that the flight condition alone gives (no loads): cheaper than a full output row.
enum class Source { kCondition, kRow, kLinearAero };

Source SourceOf(std::string_view signal) {
  if (signal == "amplification" || signal == "trim_angle_deg" || signal == "steady_spin_radps") {
    return Source::kLinearAero;
  }
  static const std::set<std::string_view> from_condition = {
      "time_s", "altitude_m", "latitude_deg", "longitude_deg", "airspeed_mps", "mach",
      "dynamic_pressure_pa", "total_aoa_deg", "aoa_deg", "sideslip_deg", "p_radps", "q_radps",
      "r_radps", "speed_earth_mps", "azimuth_deg"};
  return from_condition.count(signal) ? Source::kCondition : Source::kRow;
}

template <typename T>
T ConditionSignal(std::string_view s, const FlightCondition<T>& fc, const TrajectorySample<T>& x) {
  using std::atan2;
  const T deg(units::kRadToDeg);
  if (s == "time_s") return x.time_s;
  if (s == "altitude_m") return fc.geodetic.altitude_m;
  if (s == "latitude_deg") return fc.geodetic.latitude_rad * deg;
  if (s == "longitude_deg") return fc.geodetic.longitude_rad * deg;
  if (s == "airspeed_mps") return fc.aero.airspeed_mps;
  if (s == "mach") return fc.aero.mach;
  if (s == "dynamic_pressure_pa") return fc.aero.dynamic_pressure_pa;
  if (s == "total_aoa_deg") return fc.aero.total_aoa_rad * deg;
  if (s == "aoa_deg") return fc.aero.alpha_rad * deg;
  if (s == "sideslip_deg") return fc.aero.beta_rad * deg;
  if (s == "p_radps") return x.state(state_index::kRates);
  if (s == "q_radps") return x.state(state_index::kRates + 1);
  if (s == "r_radps") return x.state(state_index::kRates + 2);
  const Vec3<T>& v = fc.v_earth_N;
  if (s == "speed_earth_mps") return SafeNorm3(v.x(), v.y(), v.z());
  // azimuth_deg, as in output_row.cc
  T azimuth = Value(SafeHypot(v.x(), v.y())) == 0.0 ? T(0.0) : atan2(v.y(), v.x()) * deg;
  if (Value(azimuth) < 0.0) azimuth += T(360.0);
  return azimuth;
}

template <typename T>
T LinearAeroSignal(std::string_view s, const Model<T>& model, const FlightCondition<T>& fc,
                   const TrajectorySample<T>& sample) {  // of the flying stage
  const auto c = CalcLinearAeroAtCg(model.Stage(sample.stage), fc.aero.mach, sample.time_s);
  if (s == "trim_angle_deg") return c.trim_angle_rad * T(units::kRadToDeg);
  if (s == "amplification") return fc.aero.total_aoa_rad / c.trim_angle_rad;
  // steady_spin_radps: C_l_drive + C_lp p d / (2 V) = 0.
  return -c.roll_driving / c.roll_damping * T(2.0) * fc.aero.airspeed_mps / c.reference_length_m;
}

/// Every needed signal at every sample, plus the times.
template <typename T>
struct SignalTable {
  std::vector<T> time;
  std::map<std::string, std::vector<T>, std::less<>> values;
};

template <typename T>
SignalTable<T> ComputeSignals(const std::set<std::string, std::less<>>& needed,
                              const Model<T>& model, const SimulationResult<T>& result) {
  SignalTable<T> table;
  bool need_row = false;
  for (const std::string& s : needed) {
    table.values[s].reserve(result.samples.size());
    need_row = need_row || SourceOf(s) == Source::kRow;
  }
  std::optional<LaunchPoint<T>> launch;  // of the launch-relative columns
  if (need_row && !result.samples.empty()) launch = CalcLaunchPoint(model, result);
  for (const TrajectorySample<T>& sample : result.samples) {
    table.time.push_back(sample.time_s);
    if (needed.empty()) continue;
    const FlightCondition<T> fc =
        CalcFlightCondition(model, sample.time_s, sample.state, ConditionDetail::kFull);
    OutputRow<T> row;
    if (need_row) row = CalcOutputRow(model, sample, *launch);
    for (const std::string& s : needed) {
      std::vector<T>& out = table.values[s];
      switch (SourceOf(s)) {
        case Source::kCondition: out.push_back(ConditionSignal(s, fc, sample)); break;
        case Source::kLinearAero: out.push_back(LinearAeroSignal(s, model, fc, sample)); break;
        case Source::kRow: out.push_back(row[FindOutputColumn(s)]); break;
      }
    }
  }
  return table;
}

// ---------------------------------------------------------------------------------------
// Windows and reductions.

/// Runs [first, last] of consecutive samples inside the metric's window.
template <typename T>
std::vector<std::pair<std::size_t, std::size_t>> WindowRuns(const MetricSpec& m,
                                                            const SignalTable<T>& table) {
  const std::vector<T>* altitude = nullptr;
  if (m.min_altitude_m || m.max_altitude_m) altitude = &table.values.find("altitude_m")->second;
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  bool open = false;
  for (std::size_t i = 0; i < table.time.size(); ++i) {
    const double t = Value(table.time[i]);
    bool in = (!m.start_time_s || t >= *m.start_time_s - 1e-12) &&
              (!m.end_time_s || t <= *m.end_time_s + 1e-12);
    if (in && altitude != nullptr) {
      const double h = Value((*altitude)[i]);
      in = (!m.min_altitude_m || h >= *m.min_altitude_m) && (!m.max_altitude_m || h <= *m.max_altitude_m);
    }
    if (in && !open) runs.push_back({i, i});
    if (in) runs.back().second = i;
    open = in;
  }
  return runs;
}

template <typename T>
T Trapezoid(const std::vector<T>& t, const std::vector<T>& y, std::size_t a, std::size_t b,
            bool square) {
  T sum(0.0);
  for (std::size_t i = a; i < b; ++i) {
    const T f0 = square ? y[i] * y[i] : y[i];
    const T f1 = square ? y[i + 1] * y[i + 1] : y[i + 1];
    sum += T(0.5) * (f0 + f1) * (t[i + 1] - t[i]);
  }
  return sum;
}

template <typename T>
T PNorm(const std::vector<T>& t, const std::vector<T>& y,
        const std::vector<std::pair<std::size_t, std::size_t>>& runs, double p, double sign) {
  using std::abs;
  using std::pow;
  double scale = 0.0;
  for (const auto& [a, b] : runs) {
    for (std::size_t i = a; i <= b; ++i) scale = std::max(scale, std::abs(Value(y[i])));
  }
  if (scale == 0.0) return T(0.0) * y[runs.front().first];
  T weighted(0.0), weights(0.0);
  for (const auto& [a, b] : runs) {
    for (std::size_t i = a; i <= b; ++i) {
      T c = T(0.0);
      if (i > a) c += T(0.5) * (t[i] - t[i - 1]);
      if (i < b) c += T(0.5) * (t[i + 1] - t[i]);
      if (a == b) c = T(1.0);
      weighted += c * pow(abs(T(sign) * y[i]) / T(scale), p);
      weights += c;
    }
  }
  return T(sign * scale) * pow(weighted / weights, 1.0 / p);
}

template <typename T>
T Reduce(const MetricSpec& m, const SignalTable<T>& table, const Model<T>& model) {
  using std::cos;
  using std::sin;
  const std::vector<T>& t = table.time;
  if (m.reduce == MetricReduce::kFlightTime) return t.back() - t.front();
  const auto runs = WindowRuns(m, table);
  if (runs.empty()) return T(std::numeric_limits<double>::quiet_NaN());
  const std::size_t first = runs.front().first, last = runs.back().second;

  if (IsGroundDistance(m.reduce)) {
    const T rad(units::kDegToRad);
    const auto& lat = table.values.find("latitude_deg")->second;
    const auto& lon = table.values.find("longitude_deg")->second;
    const T p1 = lat[0] * rad, p2 = lat[last] * rad, dl = (lon[last] - lon[0]) * rad;
    const T range = GreatCircleDistance(p1, p2, dl, model.earth.semi_major_axis_m);
    if (m.reduce == MetricReduce::kRange) return range;
    const T bearing = GreatCircleBearing(p1, p2, dl);
    if (m.reduce == MetricReduce::kNorth) return range * cos(bearing);
    if (m.reduce == MetricReduce::kEast) return range * sin(bearing);
    const T off = bearing - table.values.find("azimuth_deg")->second[0] * rad;
    return m.reduce == MetricReduce::kDownrange ? range * cos(off) : range * sin(off);
  }

  const std::vector<T>& y = table.values.find(m.signal)->second;
  switch (m.reduce) {
    case MetricReduce::kFinal: return y[last];
    case MetricReduce::kInitial: return y[first];
    case MetricReduce::kMean:
    case MetricReduce::kIntegral:
    case MetricReduce::kIntegralSquare: {
      T integral(0.0), duration(0.0);
      for (const auto& [a, b] : runs) {
        integral += Trapezoid(t, y, a, b, m.reduce == MetricReduce::kIntegralSquare);
        duration += t[b] - t[a];
      }
      if (m.reduce != MetricReduce::kMean) return integral;
      return Value(duration) > 0.0 ? integral / duration : y[first];
    }
    default: break;
  }
  const double sign = m.reduce == MetricReduce::kMin ? -1.0 : 1.0;
  if (m.smoothing == PeakSmoothing::kPNorm) return PNorm(t, y, runs, m.p, sign);
  std::vector<T> signed_y = y;
  if (sign < 0.0) {
    for (T& v : signed_y) v = -v;
  }
  if (m.smoothing == PeakSmoothing::kSoftmax) {
    using std::exp;
    using std::log;
    const std::vector<T> z = SplineSubsamples(t, signed_y, runs, kSoftmaxPointsPerInterval);
    T top = z.front();
    for (const T& v : z) {
      if (Value(v) > Value(top)) top = v;
    }
    // w = c (sum |z|^16)^(1/16), computed relative to the largest |z| (a constant).
    using std::abs;
    using std::pow;
    double largest = 0.0;
    for (const T& v : z) largest = std::max(largest, std::abs(Value(v)));
    if (largest == 0.0) return T(sign) * top;
    T moment(0.0);
    for (const T& v : z) moment += pow(abs(v) / T(largest), 16.0);
    const T w = T(m.smoothing_width * largest) * pow(moment, 1.0 / 16.0);
    T sum(0.0);
    for (const T& v : z) sum += exp((v - top) / w);
    return T(sign) * (top + w * log(sum));
  }
  const std::vector<LocalPeak<T>> peaks = FindLocalPeaks(t, signed_y, runs);
  T best = peaks.front().value;
  for (const LocalPeak<T>& peak : peaks) {
    if (Value(peak.value) > Value(best)) best = peak.value;
  }
  return T(sign) * best;
}

}  // namespace

std::optional<MetricSpec> ParseMetricName(std::string_view name, std::string* expected) {
  MetricSpec m;
  m.name = std::string(name);
  for (const NamedMetric& named : NamedMetricTable()) {
    if (named.name == name) {
      m.signal = std::string(named.signal);
      m.reduce = named.reduce;
      return m;
    }
  }
  const auto colon = name.find(':');
  if (colon != std::string_view::npos) {
    const std::string_view reduce = name.substr(0, colon), signal = name.substr(colon + 1);
    for (const auto& [word, kind] : Reducers()) {
      if (word == reduce && IsKnownSignal(signal)) {
        m.signal = std::string(signal);
        m.reduce = kind;
        return m;
      }
    }
  }
  if (expected != nullptr) {
    std::string text = "a metric: one of ";
    for (std::string_view n : NamedMetrics()) text += std::string(n) + ", ";
    text += "or <reduce>:<signal> with reduce max, min, final, initial, mean, integral, "
            "integral_square and signal a trajectory.csv column or amplification, "
            "trim_angle_deg, steady_spin_radps (e.g. max:mach)";
    *expected = text;
  }
  return std::nullopt;
}

const std::vector<std::string_view>& NamedMetrics() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    for (const NamedMetric& m : NamedMetricTable()) n.push_back(m.name);
    return n;
  }();
  return names;
}

const char* ToString(PeakSmoothing smoothing) {
  switch (smoothing) {
    case PeakSmoothing::kNone: return "none";
    case PeakSmoothing::kSoftmax: return "softmax";
    case PeakSmoothing::kPNorm: return "pnorm";
  }
  return "?";
}

bool NeedsTrim(const MetricSpec& metric) {
  return metric.signal == "amplification";
}

template <typename T>
std::vector<T> EvaluateMetrics(const std::vector<MetricSpec>& metrics, const Model<T>& model,
                               const SimulationResult<T>& result) {
  std::set<std::string, std::less<>> needed;
  for (const MetricSpec& m : metrics) {
    if (!m.signal.empty()) needed.insert(m.signal);
    if (m.min_altitude_m || m.max_altitude_m) needed.insert("altitude_m");
    if (IsGroundDistance(m.reduce)) {
      needed.insert({"latitude_deg", "longitude_deg", "azimuth_deg"});
    }
  }
  SignalTable<T> table = ComputeSignals(needed, model, result);
  DropCrowdedSample(&table.time, &table.values);
  std::vector<T> values;
  values.reserve(metrics.size());
  for (const MetricSpec& m : metrics) values.push_back(Reduce(m, table, model));
  return values;
}

PeakLocation FindPeak(const std::vector<double>& t, const std::vector<double>& y) {
  const std::vector<LocalPeak<double>> peaks = FindLocalPeaks(t, y, {{0, t.size() - 1}});
  PeakLocation best{peaks.front().value, peaks.front().time_s};
  for (const LocalPeak<double>& p : peaks) {
    if (p.value > best.value) best = {p.value, p.time_s};
  }
  return best;
}

std::vector<double> SignalSeries(std::string_view signal, const Model<double>& model,
                                 const SimulationResult<double>& result) {
  const std::set<std::string, std::less<>> needed = {std::string(signal)};
  return ComputeSignals(needed, model, result).values.begin()->second;
}

template std::vector<double> EvaluateMetrics<double>(const std::vector<MetricSpec>&,
                                                     const Model<double>&,
                                                     const SimulationResult<double>&);
template std::vector<Jet> EvaluateMetrics<Jet>(const std::vector<MetricSpec>&, const Model<Jet>&,
                                               const SimulationResult<Jet>&);

}  // namespace sixdof
