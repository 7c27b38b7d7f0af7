#pragma once
// Parameter identification: the Chapman-Kirk / ARFDAS output-error fit of integrated equations
// of motion to measured motion, by Ceres with exact Jacobians.
//
// Each flight is one residual block: a ceres::DynamicAutoDiffCostFunction<FlightResidual, 4>
// whose parameter blocks (size 1) are the fit parameters that apply to that flight (shared
// ones are the same block in every flight). Ceres evaluates the Jacobian in passes of four
// parameters, each pass one Simulate<Jet> of the whole flight (sixdof::Jet is exactly the Jet
// type of that pass); a cost-only evaluation is one Simulate<double>.
//
// Uncertainty: the covariance of the estimates is ceres::Covariance at the solution, i.e.
// (J^T J)^-1 of the sigma-normalized residuals. Observations without a given sigma get one
// estimated from their own residuals, per flight and column (sigma^2 = RSS / (n - p n / m)),
// re-solving until the estimates settle; the covariance is then scaled by the residual
// variance of those observations, and the summary says so. A rank-deficient problem (the
// column-scaled Jacobian has a singular value below 1e-8 of the largest) is reported with the
// parameters of the near-null directions and no covariance.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sixdof/identification/fit_spec.h"

namespace sixdof {

struct ParameterEstimate {
  std::string name;    ///< EstimateName: path, with @flight when per flight
  std::string path;                ///< the parameter's paths joined by "="
  std::vector<std::string> paths;  ///< the problem paths it sets
  std::string flight;  ///< "" when shared by all flights
  double initial = 0.0;
  double estimate = 0.0;
  double std_error = 0.0;  ///< NaN when the covariance is not available
  std::optional<double> lower, upper;
  bool at_bound = false;   ///< within 1e-9 (relative) of a bound: the std error is not meaningful
  std::optional<double> max_std_error;  ///< FitParameter::max_std_error
};

/// Residual statistics of one column of one flight.
struct ObservableStatistics {
  std::string flight;
  std::string column;
  long count = 0;
  double rms = 0.0;      ///< of model - measured, column units
  double max_abs = 0.0;
  double rms_normalized = 0.0;  ///< of (model - measured) / sigma
  double max_abs_normalized = 0.0;
  bool sigma_estimated = false;  ///< some sigma of this column was estimated from residuals
  double sigma = 0.0;            ///< the one sigma in use, or the RMS of the sigmas when they vary
};

/// One observation at the estimates (residuals.csv).
struct ObservationResidual {
  int flight = 0;
  std::string column;
  double time_s = 0.0;
  double measured = 0.0;
  double fitted = 0.0;
  double residual = 0.0;  ///< fitted - measured (angles wrapped to (-180, 180] deg)
  double sigma = 0.0;
  bool sigma_estimated = false;
};

struct FitSummary {
  std::string termination;  ///< Ceres TerminationType: CONVERGENCE, NO_CONVERGENCE, FAILURE, ...;
                            ///< INTERRUPTED after SIGINT/SIGTERM (the last iterate)
  std::string message;      ///< Ceres' message
  bool converged = false;   ///< termination == CONVERGENCE
  int iterations = 0;       ///< of the last solve
  int solves = 0;           ///< > 1 when sigmas were re-estimated
  double initial_cost = 0.0;  ///< 1/2 sum of squared normalized residuals, before the first solve
  double final_cost = 0.0;
  long observations = 0;
  int parameter_count = 0;
  double reduced_chi_square = 0.0;  ///< 2 cost / (observations - parameters)
  bool sigma_estimated = false;     ///< some sigma was estimated from the residuals
  std::string sigma_note;           ///< how the uncertainties were scaled, for people

  std::vector<ParameterEstimate> parameters;
  bool covariance_available = false;
  std::string covariance_message;            ///< why not, when not
  std::vector<std::string> unidentifiable;   ///< parameters of the near-null space
  Eigen::MatrixXd covariance;                ///< in ParameterEstimate order
  Eigen::MatrixXd correlation;
  double condition_number = 0.0;             ///< of the column-scaled Jacobian
  /// "identified", or "poorly_identified" with one warning per finding (FitOptions' rule).
  std::string identifiability = "identified";
  std::vector<std::string> identifiability_warnings;

  std::vector<ObservableStatistics> statistics;
  std::vector<ObservationResidual> residuals;
  std::vector<ProblemSpec> fitted_problems;  ///< per flight, the estimates written in
  long simulations = 0;
  long failed_evaluations = 0;
  std::string first_failure;  ///< message of the first failed evaluation ("" if none)
  double wall_time_s = 0.0;
};

/// Runs the fit. Numerical outcomes (no convergence, failed simulations, rank deficiency) are
/// in the summary, never exceptions; std::invalid_argument only for a spec that LoadFitFile
/// would not produce (no flights or parameters).
FitSummary Fit(const FitSpec& spec);

}  // namespace sixdof
