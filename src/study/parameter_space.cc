#include "sixdof/study/parameter_space.h"

#include "sixdof/core/format_number.h"
#include "sixdof/core/scalar.h"
#include "sixdof/problem/problem_schema.h"

namespace sixdof {

ProblemSpec ParameterSpace::Apply(const ProblemSpec& base, std::span<const double> x) const {
  ProblemSpec spec = base;
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    for (const std::string& path : parameters_[i].paths) SetScalar(spec, path, x[i]);
  }
  return spec;
}

template <typename T>
ParameterSeeds<T> ParameterSpace::Seeds(std::span<const T> x) const {
  ParameterSeeds<T> seeds;
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    for (const std::string& path : parameters_[i].paths) seeds.emplace(path, x[i]);
  }
  return seeds;
}

std::string ParameterSpace::Describe(std::span<const double> x) const {
  std::string text;
  for (std::size_t i = 0; i < parameters_.size() && i < x.size(); ++i) {
    text += (i > 0 ? ", " : "") + parameters_[i].paths.front() + " = " + FormatNumber(x[i]);
  }
  return text;
}

template ParameterSeeds<double> ParameterSpace::Seeds<double>(std::span<const double>) const;
template ParameterSeeds<Jet> ParameterSpace::Seeds<Jet>(std::span<const Jet>) const;

}  // namespace sixdof
