#pragma once
// The terms of an optimization spec, indexed as DesignProblem indexes them: the objective terms,
// then the constraints (design_problem.cc, design_problem_robust.cc).

#include <cstddef>

#include <string>

#include "sixdof/optimization/optimization_spec.h"
#include "sixdof/study/evaluator.h"

namespace sixdof::detail {

/// Term k: the objective terms, then the constraints.
inline const StatisticSpec& StatisticOf(const OptimizationSpec& spec, std::size_t k) {
  return k < spec.objective.size() ? spec.objective[k].statistic
                                   : spec.constraints[k - spec.objective.size()].statistic;
}
inline const MetricSpec& MetricOf(const OptimizationSpec& spec, std::size_t k) {
  return k < spec.objective.size() ? spec.objective[k].metric : spec.constraints[k - spec.objective.size()].metric;
}
inline std::size_t TermCount(const OptimizationSpec& spec) { return spec.objective.size() + spec.constraints.size(); }

inline StatisticSpec& MutableStatisticOf(OptimizationSpec& spec, std::size_t k) {
  return k < spec.objective.size() ? spec.objective[k].statistic
                                   : spec.constraints[k - spec.objective.size()].statistic;
}

/// The optimizer's wording of a failed point.
inline std::string FailureMessage(PointStatus status, const std::string& message) {
  switch (status) {
    case PointStatus::kInvalidPoint: return "invalid design: " + message;
    case PointStatus::kSimulationFailed: return "simulation " + message;
    case PointStatus::kError: return "evaluation failed: " + message;
    default: return message;
  }
}

}  // namespace sixdof::detail
