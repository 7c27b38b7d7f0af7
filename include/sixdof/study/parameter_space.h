#pragma once
// The parameter space of a study: the coordinates a study varies (the optimizer's design
// variables, the fit's estimated parameters, the Monte Carlo's dispersed inputs), each a value
// written to one or more scalar paths of the base problem (the paths of `--set`:
// "aero.fin_cant_deg", "initial.p_radps", "aero.cx.scale", "aero.cx.values[3]").
//
// A point x of the space is written into a copy of the base problem (SetScalar, for messages,
// validation and the writers) and, for derivatives, passed to BuildScenario<T> as seeds of the
// same paths, so that with T = Jet the simulation carries d/dx.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// One coordinate.
struct StudyParameter {
  std::string name;                ///< for messages and reports: the path, or the paths tied by "="
  std::vector<std::string> paths;  ///< the problem scalars this value is written to (>= 1)
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double scale = 1.0;              ///< a typical magnitude (solvers see x / scale)
};

class ParameterSpace {
 public:
  ParameterSpace() = default;
  explicit ParameterSpace(std::vector<StudyParameter> parameters)
      : parameters_(std::move(parameters)) {}

  std::size_t size() const { return parameters_.size(); }
  const StudyParameter& operator[](std::size_t i) const { return parameters_[i]; }
  const std::vector<StudyParameter>& parameters() const { return parameters_; }

  /// The base problem with x written to every path (SetScalar; an InputError for a value an
  /// integer key cannot take).
  ProblemSpec Apply(const ProblemSpec& base, std::span<const double> x) const;

  /// Seeds of BuildScenario<T>: every path of parameter i gets x[i].
  template <typename T>
  ParameterSeeds<T> Seeds(std::span<const T> x) const;

  /// "path = value, ..." of a point, for messages.
  std::string Describe(std::span<const double> x) const;

 private:
  std::vector<StudyParameter> parameters_;
};

}  // namespace sixdof
