#include "sixdof/optimization/design_problem.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sixdof/analysis/linear_aero.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/dynamics/flight_condition.h"
#include "optimization/design_terms.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"

namespace sixdof {
namespace {

using detail::FailureMessage;
using detail::MetricOf;
using detail::StatisticOf;
using detail::TermCount;

constexpr std::size_t kCacheSize = 16;

ParameterSpace SpaceOf(const OptimizationSpec& spec) {
  std::vector<StudyParameter> parameters;
  for (const DesignVariableSpec& v : spec.variables) {
    parameters.push_back({v.path, {v.path}, v.lower, v.upper, v.scale});
  }
  return ParameterSpace(std::move(parameters));
}

/// The metrics of the nominal terms (nominal) or of the statistical ones.
std::vector<MetricSpec> MetricsOf(const OptimizationSpec& spec, bool nominal) {
  std::vector<MetricSpec> metrics;
  for (std::size_t k = 0; k < TermCount(spec); ++k) {
    if (StatisticOf(spec, k).IsNominal() == nominal) metrics.push_back(MetricOf(spec, k));
  }
  return metrics;
}

EvaluationRequest RequestOf(const OptimizationSpec& spec) {
  EvaluationRequest request;
  request.metrics = MetricsOf(spec, true);
  return request;
}

}  // namespace

DesignProblem::DesignProblem(OptimizationSpec spec)
    : spec_(std::move(spec)), evaluator_(spec_.base, SpaceOf(spec_), RequestOf(spec_)) {
  int nominal = 0, sampled = 0;
  for (std::size_t k = 0; k < TermCount(spec_); ++k) slot_.push_back(StatisticOf(spec_, k).IsNominal() ? nominal++ : sampled++);
  if (spec_.IsRobust()) {
    const DispersionSpec& d = spec_.dispersion;
    samples_ = std::make_unique<DispersedSamples>(spec_.base, d.inputs, d.seed.value_or(1), d.samples.value_or(64),
                                                  spec_.variables, MetricsOf(spec_, false));
    own_distributor_ = MakeLocalDistributor(1);
    distributor_ = own_distributor_.get();
  }
  BuildRows();
  std::vector<InputIssue> issues;
  const std::vector<double> x0 = Design(InitialPoint());
  try {
    ValidateProblem(SpecAt(x0));
  } catch (const InputError& e) {
    for (InputIssue issue : e.issues()) {
      issue.expected += " (at the initial design: " + evaluator_.space().Describe(x0) + ")";
      issues.push_back(issue);
    }
    throw InputError(issues);
  }
  // Every variable must reach the simulation.
  for (std::size_t i = 0; i < spec_.variables.size(); ++i) {
    const DesignVariableSpec& v = spec_.variables[i];
    if (!evaluator_.ParameterIsUsed(i, x0)) {
      issues.push_back({spec_.source_file, "variables[" + std::to_string(i + 1) + "].path", v.line,
                        QuoteTomlString(v.path),
                        "a problem scalar that the base problem uses (this one would have no "
                        "effect on the flight)"});
    }
  }
  if (issues.empty()) CheckTrimAngle(x0, &issues);
  if (!issues.empty()) throw InputError(issues);
}

void DesignProblem::BuildRows() {
  const int samples = samples_ ? static_cast<int>(samples_->size()) : 0;
  for (std::size_t k = 0; k < spec_.objective.size(); ++k) {
    const ObjectiveTermSpec& t = spec_.objective[k];
    if (t.statistic.reduce != SampleReduce::kMax) continue;
    const double sign = (spec_.maximize ? -1.0 : 1.0) * t.weight;
    if (epigraph_term_ >= 0 || !(sign > 0.0)) {
      throw InputError(InputIssue{spec_.source_file, "objective[" + std::to_string(k + 1) + "].statistic", t.line,
                                  "\"max\"",
                                  epigraph_term_ >= 0 ? "at most one max term in the objective"
                                                      : "a max term that is minimized (weight > 0 with sense = "
                                                        "\"minimize\"): its epigraph t >= every sample"});
    }
    epigraph_term_ = static_cast<int>(k);
  }
  for (std::size_t j = 0; j < spec_.constraints.size(); ++j) {
    if (spec_.constraints[j].statistic.reduce != SampleReduce::kMax) {
      rows_.push_back({static_cast<int>(j), -1});
      continue;
    }
    for (int s = 0; s < samples; ++s) rows_.push_back({static_cast<int>(j), s});  // every m_s <= upper
  }
  for (int s = 0; s < samples && epigraph_term_ >= 0; ++s) rows_.push_back({-1, s});  // m_s - t <= 0
}

void DesignProblem::CheckTrimAngle(const std::vector<double>& x0, std::vector<InputIssue>* issues) const {
  // Amplification needs a trim angle.
  int trim_line = 0;
  bool needs_trim = false;
  for (const ObjectiveTermSpec& t : spec_.objective) {
    if (NeedsTrim(t.metric) && !needs_trim) {
      needs_trim = true;
      trim_line = t.line;
    }
  }
  for (const ConstraintSpec& c : spec_.constraints) {
    if (NeedsTrim(c.metric) && !needs_trim) {
      needs_trim = true;
      trim_line = c.line;
    }
  }
  if (!needs_trim) return;
  const Scenario<double> s = evaluator_.ScenarioAt(x0);
  const FlightCondition<double> fc = CalcFlightCondition(s.model, s.initial_time_s, s.initial_state);
  const double trim = CalcLinearAeroAtCg(s.model, fc.aero.mach, s.initial_time_s).trim_angle_rad;
  if (!(trim > 0.0) || !std::isfinite(trim)) {
    issues->push_back({spec_.source_file, "resonance_amplification", trim_line, "",
                       "a base problem with a configurational asymmetry (aero.model = \"nol\", "
                       "aero.asymmetry_a_deg or asymmetry_b_deg != 0 and a cmdeltaa "
                       "coefficient): the amplification divides by the non-rolling trim angle, "
                       "which is " + FormatNumber(trim) + " rad here"});
  }
}

std::vector<double> DesignProblem::InitialPoint() const {
  std::vector<double> x;
  for (const DesignVariableSpec& v : spec_.variables) x.push_back(v.initial);
  if (epigraph_term_ >= 0) x.push_back(0.0);  // t: the solver makes it feasible
  return x;
}
std::vector<double> DesignProblem::LowerBounds() const {
  std::vector<double> x;
  for (const DesignVariableSpec& v : spec_.variables) x.push_back(v.lower);
  if (epigraph_term_ >= 0) x.push_back(-kNoBound);
  return x;
}
std::vector<double> DesignProblem::UpperBounds() const {
  std::vector<double> x;
  for (const DesignVariableSpec& v : spec_.variables) x.push_back(v.upper);
  if (epigraph_term_ >= 0) x.push_back(kNoBound);
  return x;
}
std::vector<double> DesignProblem::Scales() const {
  std::vector<double> x;
  for (const DesignVariableSpec& v : spec_.variables) x.push_back(v.scale);
  if (epigraph_term_ >= 0) x.push_back(1.0);
  return x;
}

std::string DesignProblem::VariableName(std::size_t i) const {
  return i < spec_.variables.size() ? spec_.variables[i].path
                                    : "epigraph t of " + spec_.objective[static_cast<std::size_t>(epigraph_term_)].metric.name;
}

std::optional<double> DesignProblem::ConstraintLower(std::size_t j) const {
  const Row& r = rows_[j];
  return r.constraint >= 0 && r.sample < 0 ? spec_.constraints[static_cast<std::size_t>(r.constraint)].LowerBound()
                                           : std::nullopt;
}
std::optional<double> DesignProblem::ConstraintUpper(std::size_t j) const {
  const Row& r = rows_[j];
  if (r.constraint < 0) return 0.0;  // m_s - t <= 0
  return spec_.constraints[static_cast<std::size_t>(r.constraint)].UpperBound();
}
double DesignProblem::ConstraintScale(std::size_t j) const {
  const Row& r = rows_[j];
  return r.constraint >= 0 ? spec_.constraints[static_cast<std::size_t>(r.constraint)].scale : 1.0;
}
std::string DesignProblem::ConstraintLabel(std::size_t j) const {
  const Row& r = rows_[j];
  if (r.constraint < 0) return "sample " + std::to_string(r.sample) + ": m - t <= 0";
  const std::string label = spec_.constraints[static_cast<std::size_t>(r.constraint)].Label();
  return r.sample < 0 ? label : label + " (sample " + std::to_string(r.sample) + ")";
}

ProblemSpec DesignProblem::SpecAt(const std::vector<double>& x) const { return evaluator_.SpecAt(Design(x)); }

std::vector<double> DesignProblem::Design(const std::vector<double>& x) const {
  return std::vector<double>(x.begin(), x.begin() + static_cast<long>(std::min(x.size(), design_size())));
}

double DesignProblem::MaxViolation(const Evaluation& e) const {
  double worst = 0.0;
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    const double g = e.constraints[j], scale = ConstraintScale(j);
    if (!std::isfinite(g)) return std::numeric_limits<double>::infinity();
    if (const auto lower = ConstraintLower(j)) worst = std::max(worst, (*lower - g) / scale);
    if (const auto upper = ConstraintUpper(j)) worst = std::max(worst, (g - *upper) / scale);
  }
  return worst;
}

Evaluation DesignProblem::Evaluate(const std::vector<double>& x, bool with_gradient) {
  for (const auto& [cx, ce] : cache_) {
    if (cx == x && (ce.has_gradient || !with_gradient || !ce.ok)) return ce;
  }
  // With AD the gradient costs about as much as the values' simulation again, and the
  // solvers ask for it at nearly every point they accept: compute it whenever it is cheap.
  const bool ad = spec_.solver.gradient == GradientMethod::kAutomatic;
  const bool gradient = with_gradient || (ad && UsesGradient(spec_.solver.algorithm));
  Evaluation e = Compute(x, gradient);
  cache_.emplace_front(x, e);
  if (cache_.size() > kCacheSize) cache_.pop_back();
  return e;
}

Evaluation DesignProblem::EvaluateWith(const std::vector<double>& x, GradientMethod method, double step) {
  if (method == GradientMethod::kAutomatic) return ComputeAd(x);
  Evaluation e = ComputeDouble(x);
  if (e.ok) AddFiniteDifferences(x, step, &e);
  return e;
}

Evaluation DesignProblem::Compute(const std::vector<double>& x, bool with_gradient) {
  if (!with_gradient) return ComputeDouble(x);
  return EvaluateWith(x, spec_.solver.gradient, spec_.solver.finite_difference_step);
}

void DesignProblem::Assemble(const std::vector<double>& x, Evaluation* e) const {
  const std::size_t terms = spec_.objective.size();
  double f = 0.0;
  for (std::size_t k = 0; k < terms; ++k) {
    // The epigraph term is its variable t (>= every sample's value at a feasible point).
    f += spec_.objective[k].weight * (static_cast<int>(k) == epigraph_term_ ? x[design_size()] : e->metrics[k]);
  }
  e->objective = spec_.maximize ? -f : f;
  e->constraint_values.assign(e->metrics.begin() + static_cast<long>(terms), e->metrics.end());
  for (double m : e->metrics) {
    if (!std::isfinite(m)) {
      e->ok = false;
      e->message = "a metric is not finite (empty window, or a division by a zero trim angle "
                   "or roll damping)";
      return;
    }
  }
  e->ok = true;
}

Evaluation DesignProblem::FromPoint(const std::vector<double>& x, const PointResult& point) {
  return FromPoints(x, point, {});
}

Evaluation DesignProblem::ComputeDouble(const std::vector<double>& x) {
  if (samples_) return EvaluateRobust(x, false);
  return FromPoint(x, evaluator_.Evaluate(x, false));
}

Evaluation DesignProblem::ComputeAd(const std::vector<double>& x) {
  if (samples_) return EvaluateRobust(x, true);
  return FromPoint(x, evaluator_.Evaluate(x, true));
}

std::vector<Evaluation> DesignProblem::Perturbed(const std::vector<double>& x, std::size_t i,
                                                 const std::vector<double>& offsets) {
  std::vector<std::vector<double>> points(offsets.size(), x);
  for (std::size_t k = 0; k < offsets.size(); ++k) points[k][i] += offsets[k];
  std::vector<Evaluation> evaluations;
  if (samples_) {  // each point's samples run on the distributor
    for (const std::vector<double>& p : points) evaluations.push_back(ComputeDouble(p));
    return evaluations;
  }
  const std::vector<PointResult> results = evaluator_.EvaluateBatch(points, false, *executor_);  // no epigraph here
  for (std::size_t k = 0; k < offsets.size(); ++k) evaluations.push_back(FromPoint(points[k], results[k]));
  return evaluations;
}

void DesignProblem::AddFiniteDifferences(const std::vector<double>& x, double step, Evaluation* e,
                                         bool fourth_order) {
  const std::size_t n = x.size();
  const std::size_t m = rows_.size();
  const std::vector<double> scales = Scales();
  e->objective_gradient.assign(n, 0.0);
  e->constraint_gradients.assign(m, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double h = step * scales[i];
    const std::vector<Evaluation> near = Perturbed(x, i, {h, -h});
    const Evaluation& ep = near[0];
    const Evaluation& em = near[1];
    if (fourth_order && ep.ok && em.ok) {
      // (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h: central, error O(h^4).
      const std::vector<Evaluation> far = Perturbed(x, i, {2.0 * h, -2.0 * h});
      const Evaluation& ep2 = far[0];
      const Evaluation& em2 = far[1];
      if (ep2.ok && em2.ok) {
        const auto d = [&](double a2, double a1, double b1, double b2) {
          return (a2 - 8.0 * a1 + 8.0 * b1 - b2) / (12.0 * h);
        };
        e->objective_gradient[i] = d(em2.objective, em.objective, ep.objective, ep2.objective);
        for (std::size_t j = 0; j < m; ++j) {
          e->constraint_gradients[j][i] =
              d(em2.constraints[j], em.constraints[j], ep.constraints[j], ep2.constraints[j]);
        }
        continue;
      }
    }
    const Evaluation* hi = ep.ok ? &ep : e;
    const Evaluation* lo = em.ok ? &em : e;
    if (!ep.ok && !em.ok) {
      e->ok = false;
      e->message = "finite differences: both sides failed for " + VariableName(i) + ": " + ep.message;
      return;
    }
    const double span = (ep.ok ? h : 0.0) + (em.ok ? h : 0.0);
    e->objective_gradient[i] = (hi->objective - lo->objective) / span;
    for (std::size_t j = 0; j < m; ++j) {
      e->constraint_gradients[j][i] = (hi->constraints[j] - lo->constraints[j]) / span;
    }
  }
  e->has_gradient = true;
}

std::vector<GradientCheckRow> DesignProblem::CheckGradient(const std::vector<double>& x, double step) {
  std::vector<GradientCheckRow> rows;
  const Evaluation ad = EvaluateWith(x, GradientMethod::kAutomatic, 0.0);
  if (!ad.ok) return rows;
  // Five-point central differences at each step; per function and variable, the larger step
  // of the pair of consecutive steps that agree best (a choice that does not look at AD).
  std::vector<double> steps = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
  if (step > 0.0) steps = {step};
  std::vector<Evaluation> fd;
  for (double h : steps) {
    Evaluation e = ComputeDouble(x);
    if (!e.ok) return rows;
    AddFiniteDifferences(x, h, &e, /*fourth_order=*/true);
    fd.push_back(e);
  }
  struct Picked {
    double value, step, spread;
  };
  const auto pick = [&](const auto& component) -> Picked {
    if (fd.size() == 1) return {component(fd[0]), steps[0], 0.0};
    std::size_t best = 0;
    double spread = HUGE_VAL;
    for (std::size_t k = 0; k + 1 < fd.size(); ++k) {
      const double d = std::abs(component(fd[k]) - component(fd[k + 1]));
      if (d < spread) {
        spread = d;
        best = k;
      }
    }
    // The larger step of the pair: the less round-off; its truncation is below the spread.
    return {component(fd[best]), steps[best], spread};
  };
  const auto add = [&](const std::string& function, std::size_t i, double a, Picked f) {
    const double denominator = std::max(std::abs(a), std::abs(f.value));
    rows.push_back({function, VariableName(i), a, f.value,
                    denominator == 0.0 ? 0.0 : std::abs(a - f.value) / denominator, f.step, f.spread});
  };
  const double sign = spec_.maximize ? -1.0 : 1.0;  // report d(sum w m)/dx, the user's objective
  for (std::size_t i = 0; i < x.size(); ++i) {
    add("objective", i, sign * ad.objective_gradient[i],
        pick([&](const Evaluation& e) { return sign * e.objective_gradient[i]; }));
  }
  for (std::size_t j = 0; j < rows_.size(); ++j) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      add(ConstraintLabel(j), i, ad.constraint_gradients[j][i],
          pick([&](const Evaluation& e) { return e.constraint_gradients[j][i]; }));
    }
  }
  return rows;
}

void DesignProblem::RecordFailure(const std::vector<double>& x, const std::string& message) {
  ++failures_;
  const std::string line = "evaluation failed at " + evaluator_.space().Describe(x) + ": " + message;
  if (failure_messages_.size() < 20) failure_messages_.push_back(line);
  if (failure_log_) failure_log_(line);
}

}  // namespace sixdof
