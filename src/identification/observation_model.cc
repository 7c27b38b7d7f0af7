#include "sixdof/identification/observation_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/core/scalar.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof {
namespace {

constexpr long kLoggedFailures = 5;

bool AllFinite(double x) { return std::isfinite(x); }
bool AllFinite(const Jet& x) { return std::isfinite(x.a) && x.v.allFinite(); }

template <typename T>
std::string DescribeParameters(const ParameterSpace& space, const std::vector<const ParameterMap*>& maps,
                               T const* const* parameters) {
  std::vector<double> values;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    values.push_back(maps[i]->offset + maps[i]->scale * Value(parameters[i][0]));
  }
  return space.Describe(values);
}

}  // namespace

Evaluator MakeFlightEvaluator(const ProblemSpec& problem, ParameterSpace parameters,
                              std::vector<double> times_s) {
  EvaluationRequest request;
  request.sample_times_s = std::move(times_s);
  request.validate = false;
  return Evaluator(problem, std::move(parameters), std::move(request));
}

std::string ObservationFailure(PointStatus status, const std::string& message) {
  return status == PointStatus::kSimulationFailed ? "the simulation stopped: " + message : message;
}

FlightObservations MakeFlightObservations(const FitFlight& flight) {
  const MeasurementSet& m = flight.measurements;
  FlightObservations obs;
  std::vector<int> time_index(m.time_s.size(), -1);
  for (std::size_t r = 0; r < m.time_s.size(); ++r) {
    for (const MeasuredColumn& c : m.columns) {
      if (!std::isnan(c.values[r])) {
        time_index[r] = static_cast<int>(obs.times_s.size());
        obs.times_s.push_back(m.time_s[r]);
        break;
      }
    }
  }
  for (const MeasuredColumn& c : m.columns) {
    ObservationGroup group;
    group.column = c.name;
    group.angle = IsAngleColumn(c.name);
    const auto table_sigma = flight.sigma.find(c.name);
    const int g = static_cast<int>(obs.groups.size());
    for (std::size_t r = 0; r < m.time_s.size(); ++r) {
      if (std::isnan(c.values[r])) continue;
      Observation o;
      o.time_index = time_index[r];
      o.output_column = c.output_column;
      o.group = g;
      o.measured = c.values[r];
      o.line = m.lines[r];
      if (!c.sigma.empty() && !std::isnan(c.sigma[r])) {
        o.sigma = c.sigma[r];
      } else if (table_sigma != flight.sigma.end()) {
        o.sigma = table_sigma->second;
      } else {
        o.sigma_given = false;
        group.any_estimated = true;
      }
      obs.entries.push_back(o);
    }
    obs.groups.push_back(group);
  }
  return obs;
}

template <typename T>
T NormalizedResidual(const T& model, const Observation& obs, bool angle, RobustLoss loss,
                     double a) {
  using std::log1p;
  using std::sqrt;
  T d = model - T(obs.measured);
  if (angle) d -= T(360.0 * std::round(Value(d) / 360.0));
  const T r = d / T(obs.sigma);
  const double ar = std::abs(Value(r));
  switch (loss) {
    case RobustLoss::kHuber: {
      if (ar <= a) return r;
      const T abs_r = Value(r) < 0.0 ? T(-r) : r;
      const T root = sqrt(T(2.0 * a) * abs_r - T(a * a));
      return Value(r) < 0.0 ? T(-root) : root;
    }
    case RobustLoss::kCauchy: {
      // r sqrt(log1p(x) / x), x = r^2 / a^2; the factor tends to 1 - x / 2 as x -> 0.
      const T x = r * r / T(a * a);
      const T factor = Value(x) < 1e-8 ? T(1.0) - x * T(0.5) : log1p(x) / x;
      return r * sqrt(factor);
    }
    default:
      return r;
  }
}

void EvaluationLog::Failure(const std::string& flight, const std::string& message) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  ++failures_;
  if (failures_ == 1) {
    try {
      first_failure_ = "flight " + flight + ": " + message;
    } catch (...) {
    }
  }
  if (!log_ || failures_ > kLoggedFailures) return;
  try {  // called from inside the Ceres functor: nothing may escape
    log_("warning: flight " + flight + ": evaluation failed (the step is rejected): " + message);
    if (failures_ == kLoggedFailures) log_("warning: further failed evaluations are counted, not shown");
  } catch (...) {
  }
}

std::string EvaluationLog::first_failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return first_failure_;
}

long EvaluationLog::failures() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failures_;
}

template <typename T>
bool FlightResidual::operator()(T const* const* parameters, T* residuals) const {
  try {
    std::vector<T> values;
    for (std::size_t i = 0; i < maps_.size(); ++i) {
      values.push_back(T(maps_[i]->offset) + T(maps_[i]->scale) * parameters[i][0]);
    }
    log_->CountSimulation();
    const PointRun<T> run = evaluator_->Run<T>(values);
    if (!run.ok()) {
      log_->Failure(flight_->name, ObservationFailure(run.status, run.message) + " (at " +
                                       DescribeParameters(evaluator_->space(), maps_, parameters) + ")");
      return false;
    }
    const std::vector<OutputRow<T>>& rows = run.rows;
    const std::vector<Observation>& entries = observations_->entries;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const Observation& o = entries[k];
      const ObservationGroup& g = observations_->groups[static_cast<std::size_t>(o.group)];
      residuals[k] = NormalizedResidual(rows[static_cast<std::size_t>(o.time_index)][o.output_column],
                                        o, g.angle, loss_, loss_scale_);
      if (!AllFinite(residuals[k])) {
        log_->Failure(flight_->name, "non-finite residual or derivative of " + g.column + " at t = " +
                                         FormatNumber(observations_->times_s[static_cast<std::size_t>(o.time_index)]) +
                                         " s (at " + DescribeParameters(evaluator_->space(), maps_, parameters) + ")");
        return false;
      }
    }
    return true;
  } catch (const std::exception& e) {
    try {
      log_->Failure(flight_->name, e.what());
    } catch (...) {  // the message itself could not be made
    }
  } catch (...) {
    try {
      log_->Failure(flight_->name, "unknown exception");
    } catch (...) {
    }
  }
  return false;
}

template double NormalizedResidual<double>(const double&, const Observation&, bool, RobustLoss, double);
template Jet NormalizedResidual<Jet>(const Jet&, const Observation&, bool, RobustLoss, double);
template bool FlightResidual::operator()<double>(double const* const*, double*) const;
template bool FlightResidual::operator()<Jet>(Jet const* const*, Jet*) const;

}  // namespace sixdof
