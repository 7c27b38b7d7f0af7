// The optimization spec's helpers, and its registry: the schema of optimize.toml (data
// tables of problems/optimize/FORMAT.md; the cross-field checks that need the base problem
// are load_optimization.cc's).

#include "sixdof/optimization/optimization_spec.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sixdof/core/format_number.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/optimization/optimization_schema.h"
#include "sixdof/problem/problem_schema.h"
#include "optimization/statistic_schema.h"
#include "study/metric_schema.h"

namespace sixdof {

const char* ToString(SampleReduce reduce) {
  switch (reduce) {
    case SampleReduce::kNominal: return "nominal";
    case SampleReduce::kMean: return "mean";
    case SampleReduce::kMeanStd: return "mean_std";
    case SampleReduce::kQuantile: return "quantile";
    case SampleReduce::kCvar: return "cvar";
    case SampleReduce::kChance: return "chance";
    case SampleReduce::kMax: return "max";
  }
  return "?";
}

std::string StatisticSpec::Label(const std::string& metric) const {
  const std::string percent = FormatNumber(100.0 * Alpha());
  switch (reduce) {
    case SampleReduce::kNominal: return metric;
    case SampleReduce::kMean: return "mean(" + metric + ")";
    case SampleReduce::kMeanStd: return "mean+" + FormatNumber(k.value_or(2.0)) + "std(" + metric + ")";
    case SampleReduce::kQuantile: return "p" + percent + "(" + metric + ")";
    case SampleReduce::kCvar:
    case SampleReduce::kChance: return "cvar" + percent + "(" + metric + ")";
    case SampleReduce::kMax: return "max(" + metric + ")";
  }
  return metric;
}

std::string ConstraintSpec::Label() const {
  if (statistic.reduce == SampleReduce::kChance) {
    return "P(" + metric.name + " > " + FormatNumber(statistic.above.value_or(0.0)) +
           ") <= " + FormatNumber(statistic.probability.value_or(0.05));
  }
  const std::string name = statistic.Label(metric.name);
  if (IsEquality()) return name + " = " + FormatNumber(*lower);
  std::string text;
  if (lower) text += FormatNumber(*lower) + " <= ";
  text += name;
  if (upper) text += " <= " + FormatNumber(*upper);
  return text;
}

bool OptimizationSpec::IsRobust() const {
  for (const ObjectiveTermSpec& t : objective) {
    if (!t.statistic.IsNominal()) return true;
  }
  for (const ConstraintSpec& c : constraints) {
    if (!c.statistic.IsNominal()) return true;
  }
  return false;
}

const char* BoundReached(const DesignVariableSpec& v, double x) {
  const double tolerance = 1e-6 * v.scale;
  if (std::isfinite(v.lower) && x <= v.lower + tolerance) return "lower";
  if (std::isfinite(v.upper) && x >= v.upper - tolerance) return "upper";
  return "";
}

const std::vector<std::string>& KnownAlgorithms() {
  static const std::vector<std::string> names = {"ipopt",     "LD_SLSQP",   "LD_MMA",  "LN_COBYLA",
                                                 "LN_BOBYQA", "GN_DIRECT_L", "GN_ISRES"};
  return names;
}

bool IsKnownAlgorithm(const std::string& algorithm) {
  const auto& names = KnownAlgorithms();
  return std::find(names.begin(), names.end(), algorithm) != names.end();
}

bool UsesGradient(const std::string& algorithm) {
  return algorithm == "ipopt" || algorithm.rfind("LD_", 0) == 0;
}

bool IsGlobalAlgorithm(const std::string& algorithm) { return algorithm.rfind("GN_", 0) == 0; }

void SetAlgorithm(OptimizationSpec& spec, const std::string& algorithm) {
  spec.solver.algorithm = algorithm;
  const bool gradient = UsesGradient(algorithm) || UsesGradient(spec.solver.polish);
  const PeakSmoothing fallback = gradient ? PeakSmoothing::kSoftmax : PeakSmoothing::kNone;
  const auto apply = [&](MetricSpec& m, bool given) {
    const bool peak = m.reduce == MetricReduce::kMax || m.reduce == MetricReduce::kMin;
    if (!given && peak) m.smoothing = fallback;
  };
  for (ObjectiveTermSpec& t : spec.objective) apply(t.metric, t.smoothing_given);
  for (ConstraintSpec& c : spec.constraints) apply(c.metric, c.smoothing_given);
}

// ---------------------------------------------------------------------------------------
// The registry.

namespace {

using namespace std::string_view_literals;
using metric_keys::FinishMetric;
using metric_keys::MetricKeys;
using statistic_keys::AddStatisticKeys;
using statistic_keys::CheckStatistic;

constexpr std::array kGradients = {std::pair{"ad"sv, GradientMethod::kAutomatic},
                                   std::pair{"central_difference"sv,
                                             GradientMethod::kCentralDifference}};

// --- items -------------------------------------------------------------------------------

const Schema& VariableSchema() {
  using V = DesignVariableSpec;
  static const Schema schema = SchemaOf<V>(
      "[[variables]] table",
      {Key<&V::path>("path", "",
                     "a numeric scalar of the base problem: any --set path (aero.fin_cant_deg, "
                     "initial.p_radps, aero.cx.scale, aero.cldelta.constant)")
           .Require(kRequired),
       Key<&V::initial>("initial", "", "initial value")
           .Check({NotNan()})
           .DefaultDoc("the base problem's value"),
       Key<&V::lower>("lower", "", "lower bound (finite bounds: required by GN_* and multistart)")
           .Check({NotNan()})
           .DefaultDoc("none (-inf)"),
       Key<&V::upper>("upper", "", "upper bound").Check({NotNan()}).DefaultDoc("none (inf)"),
       Key<&V::scale>("scale", "", "the solver sees the variable divided by scale")
           .Check({Finite(), Greater(0.0)})
           .DefaultDoc("upper - lower, else max(abs(initial), 1)")},
      {}, [](void* item, ReadScope& scope) { As<V>(item).line = scope.line(); });
  return schema;
}

const Schema& ObjectiveSchema() {
  using T = ObjectiveTermSpec;
  static const Schema schema = [] {
    std::vector<SchemaKey> keys = MetricKeys<T>();
    keys.push_back(Key<&T::weight>("weight", "", "the term is weight * metric").Check({NotNan()}));
    AddStatisticKeys<T>(keys);
    return SchemaOf<T>("[[objective]] table", std::move(keys), {}, [](void* item, ReadScope& scope) {
      T& term = As<T>(item);
      FinishMetric(term, scope);
      CheckStatistic(term.statistic, scope);
      if (term.statistic.reduce == SampleReduce::kChance) {
        scope.Issue("statistic", "nominal, mean, mean_std, quantile or cvar: chance is a constraint");
      }
    });
  }();
  return schema;
}

std::string SetEquals(void* item, const InputValue& value) {
  ConstraintSpec& c = As<ConstraintSpec>(item);
  c.lower = c.upper = std::get<double>(value);
  return "";
}

void FinishConstraint(void* item, ReadScope& scope) {
  ConstraintSpec& c = As<ConstraintSpec>(item);
  FinishMetric(c, scope);
  CheckStatistic(c.statistic, scope);
  if (c.statistic.reduce == SampleReduce::kChance) {
    if (!c.statistic.above) scope.Issue("above", "the limit of the chance constraint P(metric > above) <= probability");
    for (const char* key : {"lower", "upper", "equals"}) {
      if (scope.Given(key)) scope.Issue(key, "no bound: a chance constraint is P(metric > above) <= probability");
    }
  } else if (c.statistic.reduce == SampleReduce::kMax && (scope.Given("lower") || scope.Given("equals"))) {
    scope.Issue(scope.Given("lower") ? "lower" : "equals",
                "only upper: the largest sample is bounded above (max m_i <= upper, i.e. every m_i <= upper)");
  } else if (scope.Given("equals") && (scope.Given("lower") || scope.Given("upper"))) {
    scope.Issue("equals", "either equals or lower/upper, not both");
  } else if (!c.lower && !c.upper) {
    scope.Issue("upper", "at least one of lower, upper, equals");
  } else if (c.lower && c.upper && *c.lower > *c.upper) {
    scope.Issue("upper", "a number >= lower = " + FormatDouble(*c.lower));
  }
}

const Schema& ConstraintSchema() {
  using C = ConstraintSpec;
  static const Schema schema = [] {
    ValueRule number;
    number.checks = {NotNan()};
    std::vector<SchemaKey> keys = MetricKeys<C>();
    keys.push_back(Key<&C::lower>("lower", "", "lower bound of the metric").Check({NotNan()}));
    keys.push_back(Key<&C::upper>("upper", "", "upper bound of the metric").Check({NotNan()}));
    keys.push_back(CustomKey("equals", number, "lower = upper = equals (an equality)", nullptr,
                             &SetEquals)
                       .DefaultDoc("not set"));
    keys.push_back(Key<&C::scale>("scale", "", "the solver sees metric / scale (and the bounds)")
                       .Check({Finite(), Greater(0.0)}));
    AddStatisticKeys<C>(keys);
    return SchemaOf<C>("[[constraints]] table", std::move(keys), {}, &FinishConstraint);
  }();
  return schema;
}

// --- [optimization], [solver] --------------------------------------------------------------

std::string SetProblemFile(void* spec, const InputValue& value) {
  As<OptimizationSpec>(spec).base_source = std::get<std::string>(value);  // resolved on load
  return "";
}

InputValue GetSense(const void* spec) {
  return std::string(As<OptimizationSpec>(spec).maximize ? "maximize" : "minimize");
}

std::string SetSense(void* spec, const InputValue& value) {
  As<OptimizationSpec>(spec).maximize = std::get<std::string>(value) == "maximize";
  return "";
}

InputValue GetPolish(const void* spec) { return As<OptimizationSpec>(spec).solver.polish; }

std::string SetPolish(void* spec, const InputValue& value) {
  const std::string& polish = std::get<std::string>(value);
  if (!polish.empty() && (!IsKnownAlgorithm(polish) || IsGlobalAlgorithm(polish))) {
    return "\"\" or a local algorithm: ipopt, LD_SLSQP, LD_MMA, LN_COBYLA, LN_BOBYQA";
  }
  As<OptimizationSpec>(spec).solver.polish = polish;
  return "";
}

std::vector<std::string_view> AlgorithmNames() {
  std::vector<std::string_view> names;
  for (const std::string& name : KnownAlgorithms()) names.push_back(name);
  return names;
}

std::vector<SchemaKey> OptimizationKeys() {
  using O = OptimizationSpec;
  using S = SolverSpec;
  using D = DispersionSpec;
  return {
      Key<&O::name>("optimization.name", "", "name of the optimization (outputs)")
          .DefaultDoc("the file's folder name"),
      Key<&O::description>("optimization.description", "", "free text"),
      CustomKey("optimization.problem", StringRule({}, "a problem file"),
                "the base problem file, relative to this file (or an inline [base])", nullptr,
                &SetProblemFile)
          .DefaultDoc("none"),
      CustomKey("optimization.sense", StringRule({"minimize", "maximize"}),
                "minimize or maximize the objective", &GetSense, &SetSense),
      Key<&O::solver, &S::algorithm>("solver.algorithm", "", "the solver").Allow(AlgorithmNames()),
      CustomKey("solver.polish", StringRule(), "a local algorithm run from a global result",
                &GetPolish, &SetPolish),
      EnumKey<&kGradients, &O::solver, &S::gradient>(
          "solver.gradient", "forward-mode AD (ad) or central differences of the simulation"),
      Key<&O::solver, &S::finite_difference_step>("solver.finite_difference_step", "",
                                                  "central differences: h_i = step * scale_i")
          .Check({Finite(), Greater(0.0)}),
      Key<&O::solver, &S::max_iterations>("solver.max_iterations", "",
                                          "Ipopt max_iter; NLopt maxeval unless max_evaluations")
          .Check({AtLeast(0)}),
      Key<&O::solver, &S::max_evaluations>(
          "solver.max_evaluations", "", "NLopt maxeval (global algorithms: 200 per variable)")
          .Check({AtLeast(1)}),
      Key<&O::solver, &S::tolerance>("solver.tolerance", "",
                                     "Ipopt tol (acceptable_tol 100 tol); NLopt ftol_rel, xtol_rel")
          .Check({Finite(), Greater(0.0)}),
      Key<&O::solver, &S::constraint_tolerance>(
          "solver.constraint_tolerance", "",
          "on the scaled constraints; also the feasibility test of the result")
          .Check({Finite(), Greater(0.0)}),
      Key<&O::solver, &S::multistart>("solver.multistart", "",
                                      "starts: the initial point, then seeded uniform draws")
          .Check({AtLeast(1)}),
      Key<&O::solver, &S::seed>("solver.seed", "", "std::mt19937_64 seed of the draws")
          .Check({AtLeast(0)}),
      Key<&O::dispersion, &D::montecarlo>(
          "dispersion.montecarlo", "",
          "robust design: a Monte Carlo file (its dispersed inputs; relative to this file)")
          .DefaultDoc("none: no dispersion"),
      Key<&O::dispersion, &D::samples>("dispersion.samples", "", "N samples of every design evaluation")
          .Check({AtLeast(2)})
          .DefaultDoc("64"),
      Key<&O::dispersion, &D::seed>("dispersion.seed", "", "Philox seed of the N samples")
          .Check({AtLeast(0)})
          .DefaultDoc("1"),
      Key<&O::dispersion, &D::validation_samples>(
          "dispersion.validation_samples", "",
          "M independent samples re-evaluating the optimum and the nominal optimum (0: none)")
          .Check({AtLeast(0)})
          .DefaultDoc("2000"),
      Key<&O::dispersion, &D::validation_seed>("dispersion.validation_seed", "",
                                               "seed of the M samples (not the N samples' seed)")
          .Check({AtLeast(0)})
          .DefaultDoc("seed + 1"),
  };
}

std::string SetSolverOption(void* spec, const std::string& name, const InputValue& value,
                            int line) {
  SolverOption option;
  option.name = name;
  option.line = line;
  if (const auto* i = std::get_if<std::int64_t>(&value)) option.value = static_cast<long>(*i);
  if (const auto* d = std::get_if<double>(&value)) option.value = *d;
  if (const auto* s = std::get_if<std::string>(&value)) option.value = *s;
  if (const auto* b = std::get_if<bool>(&value)) option.value = std::string(*b ? "yes" : "no");
  As<OptimizationSpec>(spec).solver.options.push_back(std::move(option));
  return "";
}

std::vector<std::pair<std::string, InputValue>> SolverOptionEntries(const void* spec) {
  std::vector<std::pair<std::string, InputValue>> entries;
  for (const SolverOption& o : As<OptimizationSpec>(spec).solver.options) {
    InputValue value;
    if (const auto* l = std::get_if<long>(&o.value)) value = std::int64_t{*l};
    if (const auto* d = std::get_if<double>(&o.value)) value = *d;
    if (const auto* s = std::get_if<std::string>(&o.value)) value = *s;
    entries.emplace_back(o.name, std::move(value));
  }
  return entries;
}

SchemaTable SolverOptionsTable() {
  SchemaTable table;
  table.path = "solver.options";
  table.kind = TableKind::kOpen;
  table.doc = "passed to the solver by name (Ipopt: any option, typed as Ipopt registers it; "
              "NLopt: ftol_rel, ftol_abs, xtol_rel, xtol_abs, maxeval, maxtime, stopval, "
              "population, vector_storage, initial_step, seed, or an algorithm parameter)";
  table.value.kind = ValueKind::kScalar;
  table.set_entry = &SetSolverOption;
  table.entries = &SolverOptionEntries;
  return table;
}

SchemaTable BaseTable() {
  return SubtreeOf<&OptimizationSpec::base>(
      "base", ProblemSchema(),
      "an inline base problem: every section of a problem file under [base.*]",
      [](void*, const InputNode& node, ReadScope& scope) {
        scope.context().Scratch<const InputNode*>("base") = &node;  // read by LoadOptimization
      });
}

Schema BuildOptimizationSchema() {
  using O = OptimizationSpec;
  return SchemaOf<O>(
      "optimization", OptimizationKeys(),
      {SolverOptionsTable(),
       ArrayOf<&O::variables>("variables", VariableSchema(), "a design variable")
           .AtLeastOne("with path, lower, upper"),
       ArrayOf<&O::objective>("objective", ObjectiveSchema(), "a term of the objective")
           .AtLeastOne("with a metric")
           .OrSingleTable(),
       ArrayOf<&O::constraints>("constraints", ConstraintSchema(), "a constraint"), BaseTable()});
}

}  // namespace

const Schema& OptimizationSchema() {
  static const Schema schema = BuildOptimizationSchema();
  return schema;
}

const InputNode* InlineBaseNode(ReadScope& scope) {
  return scope.context().Scratch<const InputNode*>("base");
}

std::string FormatResolvedOptimization(const OptimizationSpec& spec) {
  std::string text = FormatCommentLine(
      "Resolved optimization: every key after defaults, --set and --algorithm; the base "
      "problem inline.");
  if (!spec.source_file.empty()) text += FormatCommentLine("Read from " + spec.source_file);
  return text + FormatSchemaTables(OptimizationSchema(), &spec);
}

}  // namespace sixdof
