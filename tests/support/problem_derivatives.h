#pragma once
// Helpers of the AD-versus-central-difference tests on problems: Jet seeds for problem scalar
// paths (path i carries derivative direction i) and the central difference of a double
// function of the problem with respect to one path.

#include <string>
#include <vector>

#include "sixdof/core/scalar.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/problem_schema.h"

namespace sixdof::testing {

/// Seeds for `paths` at their current values, path i along Jet direction i.
inline ParameterSeeds<Jet> SeedPaths(const ProblemSpec& spec, const std::vector<std::string>& paths) {
  ParameterSeeds<Jet> seeds;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    Jet x(*GetScalar(spec, paths[i]));
    x.v[static_cast<int>(i)] = 1.0;
    seeds[paths[i]] = x;
  }
  return seeds;
}

/// (f(x + h) - f(x - h)) / 2h of f(ProblemSpec) -> double at the path's value x.
template <class F>
double CentralDifference(const ProblemSpec& spec, const std::string& path, double h, F&& f) {
  const double x = *GetScalar(spec, path);
  ProblemSpec plus = spec, minus = spec;
  SetScalar(plus, path, x + h);
  SetScalar(minus, path, x - h);
  return (f(plus) - f(minus)) / (2.0 * h);
}

}  // namespace sixdof::testing
