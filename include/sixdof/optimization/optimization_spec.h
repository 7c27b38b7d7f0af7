#pragma once
// The optimization file (optimize.toml) as plain data: a base problem, design variables
// addressed by the problem's dotted paths (the same paths as `--set`), an objective (a
// weighted sum of trajectory metrics), constraints on metrics, and the solver's settings.
// Read by LoadOptimization (optimization/load_optimization.h); the format is documented in
// problems/optimize/FORMAT.md.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sixdof/montecarlo/montecarlo_spec.h"
#include "sixdof/problem/problem_spec.h"
#include "sixdof/study/metrics.h"

namespace sixdof {

inline constexpr double kNoBound = std::numeric_limits<double>::infinity();

/// [[variables]]: one design variable.
struct DesignVariableSpec {
  std::string path;        ///< "aero.fin_cant_deg", "initial.p_radps", "aero.cldelta.constant"
  double initial = 0.0;    ///< default: the base problem's value
  double lower = -kNoBound;
  double upper = kNoBound;
  double scale = 1.0;      ///< the solver sees path / scale; default upper - lower (finite
                           ///< bounds) or max(|initial|, 1)
  int line = 0;            ///< of the [[variables]] entry, for messages
};

/// How a term's metric is taken over the [dispersion] samples (optimization/sample_statistics.h):
/// the nominal flight's value (no dispersion), or a statistic of the N samples' values.
enum class SampleReduce {
  kNominal,   ///< the base problem with the design written in, undispersed
  kMean,      ///< (1/N) sum m_i
  kMeanStd,   ///< mean + k s
  kQuantile,  ///< the smooth alpha-quantile
  kCvar,      ///< the smooth CVaR at alpha (mean of the worst 1 - alpha)
  kChance,    ///< constraints: P(m > above) <= probability, as CVaR_(1 - probability) <= above
  kMax,       ///< the largest m_i, in epigraph form: an objective term is a variable t with
              ///< m_i <= t for every sample, a constraint max m_i <= upper is m_i <= upper
};

const char* ToString(SampleReduce reduce);

/// A term's statistic over the dispersion samples.
struct StatisticSpec {
  SampleReduce reduce = SampleReduce::kNominal;
  // Each parameter is set (by the reader, to its default when not given) only where the
  // statistic uses it, so the resolved copy names just those.
  std::optional<double> level;        ///< alpha of quantile and cvar (default 0.95)
  std::optional<double> k;            ///< mean_std (default 2)
  std::optional<double> width;        ///< eps of quantile, cvar, chance (metric units); default
                                      ///< 0.05 x the samples' standard deviation at the initial design
  std::optional<double> above;        ///< chance: the limit
  std::optional<double> probability;  ///< chance: the largest allowed P(m > above) (default 0.05)
  bool IsNominal() const { return reduce == SampleReduce::kNominal; }
  bool Smoothed() const {
    return reduce == SampleReduce::kQuantile || reduce == SampleReduce::kCvar || reduce == SampleReduce::kChance;
  }
  /// alpha of the smooth quantile/CVaR behind the statistic (chance: 1 - probability).
  double Alpha() const {
    return reduce == SampleReduce::kChance ? 1.0 - probability.value_or(0.05) : level.value_or(0.95);
  }
  /// "p95(peak_total_aoa_deg)", "cvar95(...)", "mean(...)", "mean+2std(...)", or the name.
  std::string Label(const std::string& metric) const;
};

/// [[objective]]: one term of the weighted sum.
struct ObjectiveTermSpec {
  MetricSpec metric;
  StatisticSpec statistic;
  double weight = 1.0;
  bool smoothing_given = false;  ///< false: "softmax" for gradient solvers, else "none"
  int line = 0;
};

/// [[constraints]]: lower <= metric <= upper (equals: both).
struct ConstraintSpec {
  MetricSpec metric;
  StatisticSpec statistic;
  std::optional<double> lower;
  std::optional<double> upper;
  double scale = 1.0;  ///< the solver sees metric / scale (and its bounds likewise)
  bool smoothing_given = false;
  int line = 0;

  bool IsEquality() const { return lower && upper && *lower == *upper; }
  /// The bounds the solver sees on the value (chance: upper = above).
  std::optional<double> LowerBound() const { return statistic.reduce == SampleReduce::kChance ? std::nullopt : lower; }
  std::optional<double> UpperBound() const {
    return statistic.reduce == SampleReduce::kChance ? statistic.above : upper;
  }
  /// "range_m = 4000", "peak_total_aoa_deg <= 1", "100 <= steady_spin_radps <= 200",
  /// "P(peak_total_aoa_deg > 1) <= 0.05".
  std::string Label() const;
};

enum class GradientMethod {
  kAutomatic,          ///< forward-mode AD through Simulate<Jet> ("ad")
  kCentralDifference,  ///< central finite differences of Simulate<double>
};

/// [solver.options] entry, passed to the solver by name.
struct SolverOption {
  std::string name;
  std::variant<double, long, std::string> value;
  int line = 0;
};

/// [solver]
struct SolverSpec {
  std::string algorithm = "ipopt";  ///< ipopt, LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA,
                                    ///< GN_DIRECT_L, GN_ISRES
  std::string polish;               ///< optional local algorithm run from a global result
  GradientMethod gradient = GradientMethod::kAutomatic;
  double finite_difference_step = 1e-6;  ///< h_i = step * scale_i
  int max_iterations = 100;              ///< Ipopt max_iter; NLopt maxeval unless given
  std::optional<long> max_evaluations;   ///< NLopt maxeval
  double tolerance = 1e-6;               ///< Ipopt tol (acceptable_tol 100 x); NLopt ftol_rel, xtol_rel
  double constraint_tolerance = 1e-6;    ///< on the scaled constraints
  int multistart = 1;                    ///< starts: the initial point, then seeded draws
  std::uint64_t seed = 1;                ///< std::mt19937_64 seed of the multistart draws
  std::vector<SolverOption> options;
  int line = 0;
};

/// [dispersion]: the robust design's samples. The Monte Carlo file gives the dispersed inputs
/// (its [[dispersed]], [[correlated]] and [[polar]] tables, checked against this file's base
/// problem, whose values are their nominals); N samples drawn once (common random numbers:
/// every design sees the same draws); an input on a design variable's path is a deviation
/// added to the design (value = design + draw - nominal). After the solve, the optimum and the
/// nominal optimum are re-evaluated on validation_samples independent samples.
struct DispersionSpec {
  std::optional<std::string> montecarlo;  ///< the Monte Carlo file, relative to this file; set:
                                          ///< the table is given (the others then hold values)
  std::optional<long> samples;            ///< N (default 64)
  std::optional<std::uint64_t> seed;      ///< of the N samples (default 1)
  std::optional<long> validation_samples;  ///< M (default 2000; 0: no validation)
  std::optional<std::uint64_t> validation_seed;  ///< default seed + 1
  MonteCarloSpec inputs;  ///< the Monte Carlo file as loaded (its base: this file's base problem)
  int line = 0;

  bool enabled() const { return montecarlo.has_value(); }
};

struct OptimizationSpec {
  std::string source_file;
  std::string name;         ///< [optimization] name; default: the folder name of the file
  std::string description;
  std::string base_source;  ///< the base problem's file, or "<file> [base]" when inline
  ProblemSpec base;
  bool maximize = false;
  std::vector<DesignVariableSpec> variables;
  std::vector<ObjectiveTermSpec> objective;
  std::vector<ConstraintSpec> constraints;
  SolverSpec solver;
  DispersionSpec dispersion;

  /// Whether any objective term or constraint is a statistic over the dispersion samples.
  bool IsRobust() const;
};

/// "lower" or "upper" when x is within 1e-6 of the variable's scale of that bound (the solver
/// stopped against it: its derivative there is not zero), else "".
const char* BoundReached(const DesignVariableSpec& variable, double x);

/// Whether the algorithm name is one of the supported ones, and its kind.
bool IsKnownAlgorithm(const std::string& algorithm);
bool UsesGradient(const std::string& algorithm);  ///< ipopt, LD_*
bool IsGlobalAlgorithm(const std::string& algorithm);  ///< GN_*
const std::vector<std::string>& KnownAlgorithms();

/// Sets the algorithm (e.g. from --algorithm) and the default smoothing of every metric that
/// does not state one: "softmax" for gradient solvers, "none" otherwise.
void SetAlgorithm(OptimizationSpec& spec, const std::string& algorithm);

}  // namespace sixdof
