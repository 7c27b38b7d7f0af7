#pragma once
// The observation model: the trajectory.csv columns of a simulated flight at the measurement
// times, and the residual functor that Ceres differentiates.
//
// One simulation per flight gives all its residuals: the flight's study evaluator
// (study/evaluator.h) with the parameters that apply to the flight as its parameter space and
// the measurement times as its sample times (samples taken from the dense output at exactly
// those times, one output row each). With T = Jet every residual carries the derivatives of the
// (up to 4) parameters seeded in that pass.

#include <atomic>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "sixdof/identification/fit_spec.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/study/evaluator.h"

namespace sixdof {

/// The evaluator of one flight: `parameters` are written to its problem, every evaluation
/// samples exactly `times_s` (ascending) and ends at the last one. No validation at trial
/// points (the problem was validated when the fit file was read).
Evaluator MakeFlightEvaluator(const ProblemSpec& problem, ParameterSpace parameters,
                              std::vector<double> times_s);

/// The fit's wording of a failed evaluation of a flight's evaluator.
std::string ObservationFailure(PointStatus status, const std::string& message);

/// One observation: a measured value of one column at one time.
struct Observation {
  int time_index = 0;     ///< into FlightObservations::times_s
  int output_column = 0;  ///< OutputColumn index
  int group = 0;          ///< into FlightObservations::groups
  double measured = 0.0;
  double sigma = 1.0;     ///< in use: given, or the current estimate
  bool sigma_given = true;
  int line = 0;           ///< of the measurement file
};

/// The observations of one column of one flight (for statistics and sigma estimation).
struct ObservationGroup {
  std::string column;
  bool angle = false;     ///< residuals modulo 360 deg
  bool any_estimated = false;
  double estimated_sigma = 1.0;  ///< for observations whose sigma is not given
};

/// The observations of one flight in residual order (by column, then by time).
struct FlightObservations {
  std::vector<double> times_s;  ///< distinct measurement times, ascending
  std::vector<Observation> entries;
  std::vector<ObservationGroup> groups;
};

/// Lays out a flight's measurements. Sigma of each value: its `<column>_sigma` cell, else the
/// flight's sigma table, else not given (estimated from the residuals by Fit).
FlightObservations MakeFlightObservations(const FitFlight& flight);

/// Residual = (model - measured) / sigma, wrapped to (-180, 180] deg for angles, then passed
/// through the robust loss as sign(r) sqrt(rho(r^2)) so that the sum of squares is the robust
/// cost of every observation on its own (Ceres would apply a loss to the whole block).
template <typename T>
T NormalizedResidual(const T& model, const Observation& obs, bool angle, RobustLoss loss,
                     double scale);

/// Collects failed evaluations (thread-safe); the first few are passed to the log.
class EvaluationLog {
 public:
  explicit EvaluationLog(std::function<void(const std::string&)> log) : log_(std::move(log)) {}
  void Failure(const std::string& flight, const std::string& message) noexcept;
  long failures() const;
  /// The message of the first failed evaluation ("" if none), for a summary under --quiet.
  std::string first_failure() const;
  void CountSimulation() { simulations_.fetch_add(1, std::memory_order_relaxed); }
  long simulations() const { return simulations_.load(); }

 private:
  mutable std::mutex mutex_;
  std::function<void(const std::string&)> log_;
  long failures_ = 0;
  std::string first_failure_;
  std::atomic<long> simulations_{0};
};

/// How the solver's variable x of a parameter maps to the problem value: offset + scale x.
/// Fit chooses offset = the initial value and scale = 1 / |dr/dvalue| there (the column norm of
/// the normalized residuals' Jacobian), so that a unit step of any variable moves the residuals
/// by about one sigma: tolerances and the covariance's conditioning do not depend on the
/// parameters' units (degrees of latitude next to a pitch damping of -300).
struct ParameterMap {
  double offset = 0.0;
  double scale = 1.0;
};

/// The Ceres functor of one flight: parameters are blocks of size 1, in the order of the
/// flight evaluator's parameter space and of `maps` (each parameter's ParameterMap, read at
/// every evaluation). Never throws: a failed build or simulation returns false to Ceres (which
/// rejects the step) and is logged.
class FlightResidual {
 public:
  FlightResidual(const FitFlight* flight, const Evaluator* evaluator,
                 std::vector<const ParameterMap*> maps, const FlightObservations* observations,
                 RobustLoss loss, double loss_scale, EvaluationLog* log)
      : flight_(flight), evaluator_(evaluator), maps_(std::move(maps)),
        observations_(observations), loss_(loss), loss_scale_(loss_scale), log_(log) {}

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const;

  int num_residuals() const { return static_cast<int>(observations_->entries.size()); }

 private:
  const FitFlight* flight_;
  const Evaluator* evaluator_;
  std::vector<const ParameterMap*> maps_;
  const FlightObservations* observations_;
  RobustLoss loss_;
  double loss_scale_;
  EvaluationLog* log_;
};

}  // namespace sixdof
