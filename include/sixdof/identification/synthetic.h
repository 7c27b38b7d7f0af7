#pragma once
// Synthetic measurements (`sixdof measure`): a simulated flight sampled at regular times with
// seeded Gaussian noise, for round-trip tests and for planning an experiment (which stations,
// which accuracy: fit the synthetic data with max_iterations = 0 at the truth to read the
// standard errors such a test would give).

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sixdof/identification/measurements.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// Standard normal deviates, identical on every platform: std::mt19937_64 (whose sequence the
/// C++ standard fixes) and the Box-Muller transform written out here (std::normal_distribution
/// is implementation-defined). Two 53-bit uniforms u1 in (0, 1], u2 in [0, 1) give
/// sqrt(-2 ln u1) cos(2 pi u2) and then sqrt(-2 ln u1) sin(2 pi u2).
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double Next();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

struct SyntheticOptions {
  std::vector<std::string> columns;  ///< observables (trajectory.csv names)
  std::vector<double> sigma;         ///< per column, or one for all; >= 0 (0: no noise)
  std::vector<double> every_s;       ///< per column, or one for all; > 0
  std::optional<double> start_s;     ///< first sample time; default the initial time
  std::optional<double> end_s;       ///< last; default the final time of the problem
  std::uint64_t seed = 1;
  bool sigma_columns = false;        ///< also write <column>_sigma columns
  long max_samples = 2'000'000;      ///< per column: more is an InputError, not an allocation
};

/// Samples column c at start + k every_s[c] (k = 0, 1, ... up to end; times of different columns
/// within 1e-9 s share a row, the others leave the cell missing) and adds sigma[c] times a
/// deviate of GaussianNoise(seed), drawn row by row, column by column in the given order.
/// Throws InputError for unknown columns, mismatched list lengths, bad values, or a window
/// outside the flight (key paths are the CLI flags); std::runtime_error when the simulation
/// fails before the end.
MeasurementSet SampleMeasurements(const ProblemSpec& spec, const SyntheticOptions& options);

}  // namespace sixdof
