#pragma once
// The Monte Carlo file (montecarlo.toml) as plain data: a base problem, the dispersed inputs
// (each a problem scalar path, --set's paths, with a distribution; jointly normal groups;
// polar pairs that disperse a magnitude and an orientation), the metrics to report with
// optional limits, and the sampling settings. Read by LoadMonteCarlo
// (montecarlo/load_montecarlo.h); the format is problems/montecarlo/FORMAT.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/problem/problem_spec.h"
#include "sixdof/study/metrics.h"

namespace sixdof {

enum class DistributionKind { kNormal, kTruncatedNormal, kUniform, kChoice };

const char* ToString(DistributionKind kind);

/// [[dispersed]]: one input. Normal and truncated normal are centred on the base problem's
/// value plus mean_offset; lower/upper (truncated normal, uniform) and the choice values are
/// values of the path itself.
struct DispersedInputSpec {
  std::string path;  ///< a problem scalar path, or "<polar name>.magnitude" / ".orientation_deg"
  DistributionKind distribution = DistributionKind::kNormal;
  double mean_offset = 0.0;
  std::optional<double> sigma;
  std::optional<double> lower;
  std::optional<double> upper;
  std::vector<double> values;   ///< choice
  std::vector<double> weights;  ///< choice; empty: equal
  double nominal = 0.0;         ///< the base problem's value (set by the loader)
  int line = 0;
};

/// [[correlated]]: jointly normal inputs, mean = base values + mean_offsets, with sigmas and a
/// correlation matrix, or a covariance matrix.
struct CorrelatedGroupSpec {
  std::vector<std::string> paths;
  std::vector<double> mean_offsets;  ///< empty: zeros
  std::vector<double> sigmas;        ///< with correlation
  std::vector<std::vector<double>> correlation;
  std::vector<std::vector<double>> covariance;  ///< instead of sigmas and correlation
  std::vector<double> nominal;                  ///< the base problem's values (loader)
  int line = 0;

  /// The covariance matrix (from covariance, or sigmas and correlation).
  std::vector<std::vector<double>> Covariance() const;
};

/// [[polar]]: a vector quantity (x_path, y_path) = magnitude (cos, sin)(orientation), so that
/// "<name>.magnitude" and "<name>.orientation_deg" are dispersible paths (a configurational
/// asymmetry delta_A, delta_B of random size and roll orientation). An undispersed one keeps
/// the base problem's value.
struct PolarPairSpec {
  std::string name;
  std::string x_path;
  std::string y_path;
  double nominal_magnitude = 0.0;        ///< of the base problem (loader)
  double nominal_orientation_deg = 0.0;  ///< atan2(y, x)
  int line = 0;
};

/// [[metrics]]: one reported metric (the study layer's metrics, with windows), and optional
/// limits: the probability that the metric exceeds `above` or falls below `below`.
struct MonteCarloMetricSpec {
  MetricSpec metric;
  std::optional<double> above;
  std::optional<double> below;
  bool smoothing_given = false;  ///< the Monte Carlo reports peaks unsmoothed by default
  int line = 0;
};

/// [point]: the event point whose dispersion is drawn in the launch site's north/east plane
/// (impact_north_m, impact_east_m): the last sample of the window (default: the whole
/// flight, i.e. the terminal event).
struct DispersionPointSpec {
  bool enabled = true;
  std::optional<double> end_time_s;
  std::optional<double> min_altitude_m;
};

struct MonteCarloSpec {
  std::string source_file;
  std::string name;  ///< default: the folder name of the file
  std::string description;
  std::string base_source;  ///< the base problem's file, or "<file> [base]" when inline
  /// [montecarlo] set: "key.path=value" entries applied to the base problem (before the
  /// command line's --set), e.g. a wind table to disperse.
  std::vector<std::string> base_set;
  ProblemSpec base;
  long samples = 1000;
  std::uint64_t seed = 1;
  long block = 0;        ///< samples per work block; 0: automatic
  double confidence = 0.95;  ///< of every interval in statistics.json
  bool linear = false;   ///< also the linear covariance analysis
  std::vector<DispersedInputSpec> dispersed;
  std::vector<CorrelatedGroupSpec> correlated;
  std::vector<PolarPairSpec> polar;
  std::vector<MonteCarloMetricSpec> metrics;
  DispersionPointSpec point;
};

}  // namespace sixdof
