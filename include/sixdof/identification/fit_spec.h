#pragma once
// What `sixdof fit FIT.toml` reads: one or more flights (a base problem and its measurements),
// the parameters to estimate (dotted problem paths, shared by all flights or one per flight),
// the measurement uncertainties and the solver options. The file format is in
// problems/fit/README.md; LoadFitFile is the only reader.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/identification/measurements.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

enum class FitSolver {
  kLevenbergMarquardt,  ///< Ceres' trust-region Levenberg-Marquardt (default)
  kDogleg,              ///< Ceres' trust-region dogleg (Powell)
};

/// Robust loss on each normalized residual r = (model - measured) / sigma; `loss_scale` is in
/// units of sigma. Huber: rho(s) = s for s <= a^2, 2 a sqrt(s) - a^2 beyond; Cauchy:
/// rho(s) = a^2 log(1 + s / a^2) (Ceres' HuberLoss and CauchyLoss, s = r^2).
enum class RobustLoss { kNone, kHuber, kCauchy };

const char* ToString(FitSolver solver);
const char* ToString(RobustLoss loss);

/// One estimated quantity: a numeric problem path (e.g. "aero.drag_coefficient",
/// "aero.cx.scale", "aero.cx.values[3]", "vehicle.inertia_y_kgm2", "initial.q_radps"), or
/// several paths tied to one value (e.g. the pitch and yaw damping of a symmetric body).
struct FitParameter {
  std::string path;                ///< the paths joined by "=" (display, messages)
  std::vector<std::string> paths;  ///< the problem paths this value is written to
  bool per_flight = false;      ///< one estimate per flight (e.g. each shot's initial state)
  std::vector<double> initial;  ///< initial value: one (shared), or one per flight
  std::optional<double> lower;  ///< bounds (Ceres box constraints)
  std::optional<double> upper;
  /// Identifiability: the largest standard error (parameter units) of an identified estimate,
  /// instead of FitOptions::max_relative_std_error |estimate| — for quantities whose value may
  /// be near zero (offsets, initial angles and rates), where a relative rule means nothing.
  std::optional<double> max_std_error;
  int line = 0;                 ///< of the [[parameter]] entry in the fit file
};

/// One flight: its base problem (validated) and measurements.
struct FitFlight {
  std::string name;
  std::string problem_file;      ///< as given (messages, fit.json)
  std::string measurements_file;
  ProblemSpec problem;
  MeasurementSet measurements;
  /// Standard deviation per observable (column units) from the fit file, [sigma] overridden by
  /// the flight's own sigma table; a `<column>_sigma` cell of the measurements overrides both.
  std::map<std::string, double, std::less<>> sigma;
};

struct FitOptions {
  FitSolver solver = FitSolver::kLevenbergMarquardt;
  int max_iterations = 100;
  /// Ceres' convergence tests, on the scaled variables (observation_model.h ParameterMap: a
  /// unit step moves the residuals by about one sigma): |delta cost| / cost, the largest
  /// projected gradient component, |delta x| / (|x| + tol).
  double function_tolerance = 1e-8;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 3.0;             ///< in units of sigma
  /// When some sigma is not given: at most this many solves, re-estimating the unknown sigmas
  /// from the residuals after each, until they change by less than 0.1 %.
  int sigma_iterations = 6;
  int num_threads = 1;                 ///< Ceres threads (1: bit-for-bit reproducible)
  /// The identifiability rule (identification/fit_identifiability.h): an estimate whose
  /// standard error exceeds this fraction of |estimate| is poorly identified (0: not checked).
  /// 0.5: the 2-sigma interval then contains zero, the sign itself is not established.
  double max_relative_std_error = 0.5;
  /// Two estimates correlated above this (magnitude) are poorly identified (1: not checked).
  /// 0.999: the variance inflation 1 / (1 - rho^2) is 500, each standard error over 22 times
  /// what it would be alone. Roll damping and fin-cant drive of a spinning body are correlated
  /// ~0.99 by the physics (the steady spin fixes their ratio) and still well determined.
  double max_correlation = 0.999;
  /// A poorly identified estimate makes the fit a numerical failure (exit 3), not a warning.
  bool strict_identifiability = false;
  /// Warnings (failed simulations, a parameter without effect, sigma re-estimates) and, when
  /// `progress` is null, the progress lines; null: silent.
  std::function<void(const std::string&)> log;
  /// Progress, one line per iteration (the CLI's updating status line); null: through `log`.
  std::function<void(const std::string&)> progress;
};

struct FitSpec {
  std::string source_file;  ///< the fit file (messages)
  std::string name;         ///< [fit] name; default: the folder of a file named fit.toml, else its stem
  std::string description;
  std::vector<FitFlight> flights;
  std::vector<FitParameter> parameters;
  FitOptions options;
};

/// Reads and checks a fit file: TOML syntax, known keys and types, the flights' problems
/// (LoadProblem + ValidateProblem; paths relative to the fit file's folder), their measurement
/// files, measurement times within each problem's [initial time, final time], parameter paths
/// that every problem concerned uses (a path a flight's problem does not use would have no
/// effect), initial values (default: the problems' values) within the bounds, sigma values
/// > 0 and naming observables. Every issue is collected and thrown as one InputError naming
/// the file, line, key, value and what was expected.
FitSpec LoadFitFile(const std::filesystem::path& file);

/// Parses fit-file text; relative paths are resolved against `base_dir`.
FitSpec ParseFitFile(std::string_view toml_text, const std::string& source_name,
                     const std::filesystem::path& base_dir);

/// Display name of one estimate: the path, with "@flight" for a per-flight parameter.
std::string EstimateName(const FitParameter& parameter, const std::string& flight);

}  // namespace sixdof
