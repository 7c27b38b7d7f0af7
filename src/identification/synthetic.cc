#include "sixdof/identification/synthetic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/core/units.h"
#include "sixdof/identification/observation_model.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/simulation/output_row.h"

namespace sixdof {
namespace {

constexpr double kSameTime = 1e-9;  // s: samples of different columns this close share a row

double Uniform53(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;  // [0, 1)
}

/// t itself, or the 12-significant-digit decimal within 1e-12 s of it (0.04 rather than the
/// 0.04000000000000001 of 0.004 + 9 * 0.004), so that sample times print as they were meant.
double TidyTime(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", t);
  const double tidy = std::strtod(text, nullptr);
  return std::abs(tidy - t) <= 1e-12 * std::max(1.0, std::abs(t)) ? tidy : t;
}

double PerColumn(const std::vector<double>& values, std::size_t c) {
  return values.size() == 1 ? values[0] : values[c];
}

void Check(bool ok, std::vector<InputIssue>* issues, std::string flag, std::string value,
           std::string expected) {
  if (!ok) issues->push_back({"", std::move(flag), 0, std::move(value), std::move(expected)});
}

}  // namespace

double GaussianNoise::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - Uniform53(engine_);  // (0, 1]: the logarithm is finite
  const double u2 = Uniform53(engine_);
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * units::kPi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

namespace {

/// Every flag checked; InputError listing the issues. Returns the sampling window.
std::pair<double, double> CheckOptions(const ProblemSpec& spec, const SyntheticOptions& o) {
  const std::size_t n = o.columns.size();
  std::vector<InputIssue> issues;
  Check(n > 0, &issues, "--columns", "", "one or more observables (trajectory.csv column names)");
  const std::vector<std::string_view> names = ObservableColumnNames();
  for (const std::string& c : o.columns) {
    std::string expected = "an observable: a trajectory.csv column other than time_s and step_s";
    if (const auto near = NearestName(c, names)) expected += "; did you mean " + std::string(*near) + "?";
    Check(IsObservableColumn(c), &issues, "--columns", c, expected);
    Check(std::count(o.columns.begin(), o.columns.end(), c) == 1, &issues, "--columns", c, "each column once");
  }
  Check(o.sigma.size() == 1 || o.sigma.size() == n, &issues, "--sigma", std::to_string(o.sigma.size()) + " values",
        "one standard deviation, or one per column (" + std::to_string(n) + ")");
  for (double s : o.sigma) Check(std::isfinite(s) && s >= 0.0, &issues, "--sigma", FormatNumber(s), "a standard deviation >= 0");
  Check(o.every_s.size() == 1 || o.every_s.size() == n, &issues, "--every", std::to_string(o.every_s.size()) + " values",
        "one sample spacing, or one per column (" + std::to_string(n) + ")");
  for (double e : o.every_s) Check(std::isfinite(e) && e > 0.0, &issues, "--every", FormatNumber(e), "a sample spacing > 0 s");
  const double t0 = spec.initial.time_s;
  const double t1 = spec.termination.time_s;
  const double start = o.start_s.value_or(t0);
  const double end = o.end_s.value_or(t1);
  Check(start >= t0 && start <= t1, &issues, "--start", FormatNumber(start),
        "a time within the flight, " + FormatNumber(t0) + " to " + FormatNumber(t1) + " s");
  Check(end >= start && end <= t1, &issues, "--end", FormatNumber(end),
        "a time from --start (" + FormatNumber(start) + ") to the final time " + FormatNumber(t1) + " s");
  for (std::size_t c = 0; c < n && c < o.every_s.size(); ++c) {
    const double every = PerColumn(o.every_s, c);
    if (!(every > 0.0) || !(end >= start)) continue;
    // Also catches a spacing below the resolution of the times (start + k every == start).
    const double count = std::floor((end - start) / every) + 1.0;
    Check(count <= static_cast<double>(o.max_samples) && start + every > start, &issues, "--every",
          FormatNumber(every),
          "a sample spacing giving at most " + std::to_string(o.max_samples) + " samples from " +
              FormatNumber(start) + " to " + FormatNumber(end) + " s (this one gives " +
              FormatNumber(count) + "; --max-samples raises the limit)");
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return {start, end};
}

}  // namespace

MeasurementSet SampleMeasurements(const ProblemSpec& spec, const SyntheticOptions& o) {
  const std::size_t n = o.columns.size();
  const auto [start, end] = CheckOptions(spec, o);

  // Sample times per column, merged into rows.
  std::vector<std::vector<double>> column_times(n);
  std::vector<double> all;
  for (std::size_t c = 0; c < n; ++c) {
    const double every = PerColumn(o.every_s, c);
    for (long k = 0;; ++k) {
      const double t = TidyTime(start + static_cast<double>(k) * every);
      if (t > end + kSameTime) break;
      column_times[c].push_back(std::min(t, end));
      all.push_back(std::min(t, end));
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<double> times;
  for (double t : all) {
    if (times.empty() || t - times.back() > kSameTime) times.push_back(t);
  }

  const PointRun<double> run = MakeFlightEvaluator(spec, {}, times).Run<double>({});
  if (!run.ok()) {
    throw std::runtime_error("the simulation of " + spec.source_file +
                             " failed: " + ObservationFailure(run.status, run.message));
  }
  const std::vector<OutputRow<double>>& rows = run.rows;

  MeasurementSet m;
  m.time_s = times;
  m.lines.assign(times.size(), 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < n; ++c) {
    MeasuredColumn column;
    column.name = o.columns[c];
    column.output_column = FindOutputColumn(column.name);
    column.file_column = static_cast<int>(c) + 2;
    column.values.assign(times.size(), nan);
    if (o.sigma_columns) column.sigma.assign(times.size(), nan);
    m.columns.push_back(std::move(column));
  }
  GaussianNoise noise(o.seed);
  std::vector<std::size_t> next(n, 0);
  for (std::size_t r = 0; r < times.size(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      const std::vector<double>& ct = column_times[c];
      if (next[c] >= ct.size() || std::abs(ct[next[c]] - times[r]) > kSameTime) continue;
      ++next[c];
      MeasuredColumn& column = m.columns[c];
      const double sigma = PerColumn(o.sigma, c);
      column.values[r] = rows[r][column.output_column] + sigma * noise.Next();
      if (o.sigma_columns && sigma > 0.0) column.sigma[r] = sigma;
    }
  }
  return m;
}

}  // namespace sixdof
