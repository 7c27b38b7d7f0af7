#pragma once
// The inputs of a Monte Carlo study and how a sample's values reach the base problem.
//
// Inputs (samples.csv's input columns, in this order): every [[dispersed]] path in file
// order, then every [[correlated]] group's paths. Sample i's inputs depend on (seed, i) only
// (montecarlo/philox.h): [[dispersed]] entry k draws the first uniform of stream k,
// [[correlated]] group g the first n uniforms of stream kGroupStreamBase + g, so adding an
// input never changes what the others draw.
//
// Problem paths (the study's parameter space): the inputs' paths, except that the inputs
// "<polar>.magnitude" and "<polar>.orientation_deg" of a [[polar]] pair write its x_path and
// y_path as magnitude (cos, sin)(orientation) (an undispersed one of the two keeps the base
// problem's value).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sixdof/montecarlo/distributions.h"
#include "sixdof/montecarlo/montecarlo_spec.h"

namespace sixdof {

inline constexpr std::uint32_t kGroupStreamBase = 1u << 20;

class SampleDesign {
 public:
  /// Requires a spec checked by LoadMonteCarlo (valid parameters, positive definite groups).
  explicit SampleDesign(const MonteCarloSpec& spec);

  /// The inputs' names (their paths as written).
  const std::vector<std::string>& input_names() const { return input_names_; }
  std::size_t input_count() const { return input_names_.size(); }

  /// Sample `index`'s inputs.
  std::vector<double> Draw(std::uint64_t seed, std::uint64_t index) const;

  /// Mean and covariance of the inputs (closed forms of each distribution; block diagonal
  /// with the groups' matrices): the linear analysis' input statistics.
  std::vector<double> Means() const;
  std::vector<std::vector<double>> Covariance() const;

  /// The problem paths the inputs write, and their values for inputs x.
  const std::vector<std::string>& problem_paths() const { return problem_paths_; }
  std::vector<double> ProblemValues(std::span<const double> inputs) const;
  /// d(problem values)/d(inputs) at x: the identity but for polar pairs.
  std::vector<std::vector<double>> ProblemJacobian(std::span<const double> inputs) const;

 private:
  /// A problem path and where its value comes from.
  struct Target {
    int input = -1;        ///< the input written directly, or -1 for a polar coordinate
    int polar = -1;        ///< polar pair index
    bool y = false;        ///< polar: the y coordinate
  };
  struct Polar {
    int magnitude_input = -1;  ///< -1: the nominal magnitude
    int orientation_input = -1;
    double magnitude = 0.0;
    double orientation_deg = 0.0;
  };

  std::vector<std::string> input_names_;
  std::vector<ScalarDistribution> scalar_;  ///< per [[dispersed]] entry
  std::vector<JointNormalGroup> groups_;
  std::vector<Polar> polar_;
  std::vector<std::string> problem_paths_;
  std::vector<Target> targets_;
};

}  // namespace sixdof
