#pragma once
// The robust design's dispersion samples: a fixed set of Monte Carlo samples (montecarlo/
// sample_design.h, drawn once from (seed, index), so every design sees the same draws: common
// random numbers) and their flights at a design x through the study evaluator.
//
// Sample s at design x: the base problem with the sample's values written to the dispersed
// paths that are not design variables; on a design variable's path the sample's deviation from
// the nominal (draw - base value) is added to the design, x_s = x + d_s. The evaluator's
// parameters are the design variables only, so one Jet pass (up to four variables) gives the
// sample's metrics and d/dx (d x_s / d x = I).
//
// EvaluateAll runs the N samples on a Distributor (threads, MPI ranks) and returns, on every
// rank, the same results in sample order: the coordinator's results are broadcast as bytes, so a
// reduction over them is the same bit for bit whatever the executor.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sixdof/montecarlo/montecarlo_spec.h"
#include "sixdof/montecarlo/sample_design.h"
#include "sixdof/optimization/optimization_spec.h"
#include "sixdof/study/distributor.h"
#include "sixdof/study/evaluator.h"

namespace sixdof {

class DispersedSamples {
 public:
  /// Samples [0, count) of `inputs` (checked by LoadDispersedInputs against `base`) with
  /// `seed`; `metrics` are evaluated for every sample.
  DispersedSamples(const ProblemSpec& base, const MonteCarloSpec& inputs, std::uint64_t seed, long count,
                   const std::vector<DesignVariableSpec>& variables, std::vector<MetricSpec> metrics);

  std::size_t size() const { return static_cast<std::size_t>(count_); }
  const std::vector<MetricSpec>& metrics() const { return request_.metrics; }
  const SampleDesign& design() const { return design_; }
  std::uint64_t seed() const { return seed_; }

  /// Sample s at design x (thread-safe); the gradient is d metrics / d x.
  PointResult Evaluate(std::size_t s, std::span<const double> x, bool with_gradient) const;
  /// The problem of sample s at design x (for reports and tests).
  ProblemSpec SampleProblem(std::size_t s, std::span<const double> x) const;

  /// Every sample at x on `distributor` (collective with MPI: every rank calls it with the same
  /// x); on every rank the results in sample order.
  std::vector<PointResult> EvaluateAll(std::span<const double> x, bool with_gradient,
                                       Distributor& distributor) const;

 private:
  /// Sample s's evaluator (base with its non-design values) and its design offset d_s.
  Evaluator SampleEvaluator(std::size_t s, std::vector<double>* offset) const;

  ProblemSpec base_;
  SampleDesign design_;
  std::uint64_t seed_;
  long count_;
  ParameterSpace design_space_;
  EvaluationRequest request_;
  /// Per problem path of the sample design: the design variable it shifts, or -1.
  std::vector<int> design_index_;
  std::vector<double> nominal_;  ///< the base problem's value of each problem path
};

/// PointResult as bytes and back (exact: doubles as their bits), for the distributor.
std::string SerializePointResult(const PointResult& result);
PointResult DeserializePointResult(const std::string& bytes);

}  // namespace sixdof
