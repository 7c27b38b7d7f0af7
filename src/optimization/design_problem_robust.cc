// The robust terms of DesignProblem (design_problem.h): the dispersion samples' metrics reduced
// to statistics (sample_statistics.h), their gradients summed in sample order.

#include <algorithm>
#include <cmath>

#include "optimization/design_terms.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/sample_statistics.h"

namespace sixdof {
namespace {

using detail::FailureMessage;
using detail::MutableStatisticOf;
using detail::StatisticOf;
using detail::TermCount;

/// The statistic of the samples' values (the width resolved).
SampleStatistic Reduce(const StatisticSpec& s, std::span<const double> m) {
  switch (s.reduce) {
    case SampleReduce::kMean: return SampleMean(m);
    case SampleReduce::kMeanStd: return SampleMeanPlusStd(m, s.k.value_or(2.0));
    case SampleReduce::kQuantile: return SmoothQuantile(m, s.Alpha(), *s.width);
    case SampleReduce::kCvar:
    case SampleReduce::kChance: return SmoothCvar(m, s.Alpha(), *s.width);
    case SampleReduce::kMax: {  // reported; the solver sees the epigraph rows
      SampleStatistic out{-HUGE_VAL, std::vector<double>(m.size(), 0.0)};
      std::size_t largest = 0;
      for (std::size_t i = 0; i < m.size(); ++i) {
        if (m[i] > out.value) {
          out.value = m[i];
          largest = i;
        }
      }
      if (!m.empty()) out.weights[largest] = 1.0;
      return out;
    }
    case SampleReduce::kNominal: break;
  }
  return {NAN, {}};
}

}  // namespace

Evaluation DesignProblem::FromPoints(const std::vector<double>& x, const PointResult& point,
                                     const std::vector<PointResult>& samples) {
  Evaluation e;
  const PointResult* failed = point.ok() ? nullptr : &point;
  for (const PointResult& r : samples) failed = failed != nullptr || r.ok() ? failed : &r;
  if (failed != nullptr) {
    e.message = (failed == &point ? "" : "dispersion ") + FailureMessage(failed->status, failed->message);
    RecordFailure(x, e.message);
    return e;
  }
  const std::size_t n = design_size(), solver_n = x.size(), terms = TermCount(spec_);
  bool gradient = point.has_gradient || (point.metrics.empty() && !samples.empty());
  for (const PointResult& r : samples) gradient = gradient && r.has_gradient;
  std::vector<std::vector<double>> term_gradient(terms, std::vector<double>(solver_n, 0.0));
  for (std::size_t k = 0; k < terms; ++k) {
    const StatisticSpec& statistic = StatisticOf(spec_, k);
    const auto slot = static_cast<std::size_t>(slot_[k]);
    if (statistic.IsNominal()) {
      e.metrics.push_back(point.metrics[slot]);
      if (gradient) std::copy(point.gradient[slot].begin(), point.gradient[slot].end(), term_gradient[k].begin());
      continue;
    }
    std::vector<double> values;
    for (const PointResult& r : samples) values.push_back(r.metrics[slot]);
    const SampleStatistic reduced = Reduce(statistic, values);
    e.metrics.push_back(reduced.value);
    if (!gradient) continue;
    for (std::size_t s = 0; s < samples.size(); ++s) {  // in sample order: the same sum everywhere
      for (std::size_t i = 0; i < n; ++i) term_gradient[k][i] += reduced.weights[s] * samples[s].gradient[slot][i];
    }
  }
  Assemble(x, &e);
  if (!e.ok) return e;
  // The solver's rows: a constraint's value, a max constraint's samples, the epigraph rows.
  const std::size_t objective_terms = spec_.objective.size();
  const auto sample_row = [&](std::size_t s, std::size_t term, bool epigraph, std::vector<double>* g) {
    const auto slot = static_cast<std::size_t>(slot_[term]);
    if (gradient) {
      g->assign(solver_n, 0.0);
      std::copy(samples[s].gradient[slot].begin(), samples[s].gradient[slot].end(), g->begin());
      if (epigraph) (*g)[n] = -1.0;
    }
    return samples[s].metrics[slot] - (epigraph ? x[n] : 0.0);
  };
  for (const Row& r : rows_) {
    std::vector<double> g;
    if (r.constraint >= 0 && r.sample < 0) {
      const std::size_t term = objective_terms + static_cast<std::size_t>(r.constraint);
      e.constraints.push_back(e.metrics[term]);
      g = term_gradient[term];
    } else if (r.constraint >= 0) {
      e.constraints.push_back(sample_row(static_cast<std::size_t>(r.sample),
                                         objective_terms + static_cast<std::size_t>(r.constraint), false, &g));
    } else {
      e.constraints.push_back(sample_row(static_cast<std::size_t>(r.sample), static_cast<std::size_t>(epigraph_term_),
                                         true, &g));
    }
    if (gradient) e.constraint_gradients.push_back(std::move(g));
  }
  if (!gradient) return e;
  e.objective_gradient.assign(solver_n, 0.0);
  const double sign = spec_.maximize ? -1.0 : 1.0;
  for (std::size_t k = 0; k < objective_terms; ++k) {
    if (static_cast<int>(k) == epigraph_term_) {
      e.objective_gradient[n] += sign * spec_.objective[k].weight;  // d(w t)/dt
      continue;
    }
    for (std::size_t i = 0; i < solver_n; ++i) {
      e.objective_gradient[i] += sign * spec_.objective[k].weight * term_gradient[k][i];
    }
  }
  e.has_gradient = true;
  return e;
}

Evaluation DesignProblem::EvaluateRobust(const std::vector<double>& x, bool with_gradient) {
  if (!widths_resolved_) ResolveWidths();
  PointResult nominal;
  nominal.status = PointStatus::kOk;
  const std::vector<double> design = Design(x);
  if (!evaluator_.request().metrics.empty()) nominal = evaluator_.Evaluate(design, with_gradient);
  const std::vector<PointResult> samples = samples_->EvaluateAll(design, with_gradient, *distributor_);
  sample_simulations_ += static_cast<long>(samples.size());
  return FromPoints(x, nominal, samples);
}

void DesignProblem::ResolveWidths() {
  widths_resolved_ = true;
  bool needed = false;
  for (std::size_t k = 0; k < TermCount(spec_); ++k) {
    const StatisticSpec& s = StatisticOf(spec_, k);
    needed = needed || (s.Smoothed() && !s.width);
  }
  if (!needed) return;
  const std::vector<PointResult> samples = samples_->EvaluateAll(Design(InitialPoint()), false, *distributor_);
  sample_simulations_ += static_cast<long>(samples.size());
  for (std::size_t k = 0; k < TermCount(spec_); ++k) {
    StatisticSpec& s = MutableStatisticOf(spec_, k);
    if (!s.Smoothed() || s.width) continue;
    std::vector<double> values;
    for (const PointResult& r : samples) {
      if (r.ok() && std::isfinite(r.metrics[static_cast<std::size_t>(slot_[k])])) {
        values.push_back(r.metrics[static_cast<std::size_t>(slot_[k])]);
      }
    }
    const double mean = values.empty() ? 0.0 : SampleMean(values).value;
    const double std_dev = values.size() < 2 ? 0.0 : SampleMeanPlusStd(values, 1.0).value - mean;
    // 0.05 sigma: the smooth quantile is then within ~0.05 sigma of the order statistics
    // (the quantile's own sampling error at N = 64 is ~0.2 sigma); a degenerate spread takes a
    // width relative to the value.
    s.width = std_dev > 0.0 ? 0.05 * std_dev : 1e-6 * std::max(std::abs(mean), 1.0);
  }
}

}  // namespace sixdof
