// Reading optimize.toml through its schema (optimization_schema.h), then the checks that need
// the base problem: the base itself (a file, or the inline [base] read by the problem
// schema), each variable's path, default initial value, bounds and scale, and what the
// solver needs.

#include "sixdof/optimization/load_optimization.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "sixdof/core/error.h"
#include "sixdof/input/document.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/nearest_name.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/optimization/optimization_schema.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"
#include "sixdof/problem/validate_problem.h"
#include "study/study_base.h"

namespace sixdof {
namespace {

/// Initial value (default: the base problem's), bounds and scale of one variable.
void CheckVariable(DesignVariableSpec& v, const ProblemSpec* base, std::set<std::string>& seen,
                   ReadScope& item) {
  std::optional<double> value;
  if (base != nullptr && !(value = BasePathValue(*base, v.path, item))) return;
  if (!seen.insert(v.path).second) item.Issue("path", "a path not already a variable");
  if (!item.Given("initial")) v.initial = value.value_or(0.0);
  const auto shown = [&](std::string_view key, double number) -> std::optional<std::string> {
    if (item.Given(key)) return std::nullopt;
    return FormatDouble(number);
  };
  if (!(v.lower < v.upper)) {
    item.Issue("upper", "a number > lower = " + FormatDouble(v.lower), shown("upper", v.upper));
  } else if (!(v.initial >= v.lower && v.initial <= v.upper) &&
             (base != nullptr || item.Given("initial"))) {
    item.Issue("initial",
               "a value within [lower, upper] = [" + FormatDouble(v.lower) + ", " +
                   FormatDouble(v.upper) + "]" +
                   (item.Given("initial") ? "" : " (the base problem's value is outside)"),
               shown("initial", v.initial));
  }
  if (!item.Given("scale")) {
    const bool bounded = std::isfinite(v.lower) && std::isfinite(v.upper);
    v.scale = bounded ? v.upper - v.lower : std::max(std::abs(v.initial), 1.0);
  }
}

/// Global searches and multistart draw within the bounds: they must be finite.
void CheckBounds(const OptimizationSpec& spec, ReadContext& context) {
  const bool needs_bounds = IsGlobalAlgorithm(spec.solver.algorithm) || spec.solver.multistart > 1;
  for (std::size_t i = 0; i < spec.variables.size() && needs_bounds; ++i) {
    const DesignVariableSpec& v = spec.variables[i];
    if (std::isfinite(v.lower) && std::isfinite(v.upper)) continue;
    const std::string who = spec.solver.multistart > 1 ? std::string("multistart draws")
                                                       : spec.solver.algorithm + " searches";
    context.AddIssue(InputIssue{spec.source_file, "variables[" + std::to_string(i + 1) + "]",
                                v.line, QuoteTomlString(v.path),
                                "finite lower and upper bounds: " + who + " within them"});
  }
}

/// [dispersion]: the Monte Carlo file's inputs for the base problem, the defaults written in;
/// statistics need it, and a design variable may not be a polar pair's coordinate.
void LoadDispersion(OptimizationSpec& spec, bool has_base, ReadScope& scope) {
  DispersionSpec& d = spec.dispersion;
  ReadContext& context = scope.context();
  const auto term_issue = [&](const char* array, std::size_t i, const StatisticSpec& s) {
    if (s.IsNominal() || d.enabled()) return;
    ReadScope item = ItemScope(context, array, i);
    item.Issue("statistic", "\"nominal\", or a [dispersion] table naming the Monte Carlo file whose samples "
                            "the statistic is taken over");
  };
  for (std::size_t i = 0; i < spec.objective.size(); ++i) term_issue("objective", i, spec.objective[i].statistic);
  for (std::size_t i = 0; i < spec.constraints.size(); ++i) term_issue("constraints", i, spec.constraints[i].statistic);
  if (!d.enabled()) return;
  d.line = scope.LineOf("dispersion");
  d.samples = d.samples.value_or(64);
  d.seed = d.seed.value_or(1);
  d.validation_samples = d.validation_samples.value_or(2000);
  d.validation_seed = d.validation_seed.value_or(*d.seed + 1);
  if (*d.validation_samples > 0 && *d.validation_seed == *d.seed) {
    scope.Issue("dispersion.validation_seed", "a seed other than dispersion.seed = " + std::to_string(*d.seed) +
                                                  " (the validation samples must be independent)");
  }
  const std::uintmax_t max_samples = CurrentInputPolicy().max_samples;
  for (const auto& [key, n] : {std::pair{"dispersion.samples", *d.samples},
                               std::pair{"dispersion.validation_samples", *d.validation_samples}}) {
    if (static_cast<std::uintmax_t>(n) > max_samples) {
      scope.Issue(key, "at most " + std::to_string(max_samples) + " samples (--max-samples raises the limit)");
    }
  }
  if (!has_base) return;
  const ResolvedReference reference = ResolveInputReference(spec.source_file, *d.montecarlo);
  if (reference.refused) {
    scope.Issue("dispersion.montecarlo", *reference.refused);
    return;
  }
  try {
    d.inputs = LoadDispersedInputs(reference.path, spec.base);
  } catch (const InputError& error) {
    for (const InputIssue& issue : error.issues()) context.AddIssue(issue);
    return;
  }
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    for (const PolarPairSpec& p : d.inputs.polar) {
      if (spec.variables[i].path != p.x_path && spec.variables[i].path != p.y_path) continue;
      ReadScope item = ItemScope(context, "variables", i);
      item.Issue("path", "a path that is not a coordinate of the Monte Carlo file's [[polar]] " + p.name +
                             " (its samples write it)");
    }
  }
}

void ApplyAlgorithmFlag(const std::string& algorithm, OptimizationSpec& spec,
                        ReadContext& context) {
  if (algorithm.empty()) return;
  if (IsKnownAlgorithm(algorithm)) {
    spec.solver.algorithm = algorithm;
    return;
  }
  std::string known;
  for (const std::string& a : KnownAlgorithms()) known += (known.empty() ? "" : ", ") + a;
  context.AddIssue({"", "--algorithm", 0, algorithm, "one of: " + known});
}

}  // namespace

OptimizationSpec ParseOptimization(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& base_overrides,
                                   const std::string& algorithm) {
  const InputDocument document = ParseInputDocument(text, source_name);
  if (document.syntax_issue) throw InputError(*document.syntax_issue);
  OptimizationSpec spec;
  spec.source_file = source_name;
  spec.name = std::filesystem::path(source_name).parent_path().filename().string();
  ReadContext context(source_name);
  ReadScope scope(context, "", 0);
  ReadTable(OptimizationSchema(), document.root, &spec, scope);
  ApplyAlgorithmFlag(algorithm, spec, context);
  if (!scope.Given("optimization")) {
    scope.IssueAt(0, "optimization", "",
                  "a table [optimization] with problem = \"base problem file\"");
  }
  FinishTable(OptimizationSchema(), &spec, scope);
  spec.solver.line = scope.Given("solver") ? scope.LineOf("solver") : 0;
  const bool has_base =
      LoadStudyBase("optimization", InlineBaseNode(scope), base_overrides, &spec.base_source,
                    &spec.base, scope);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    DesignVariableSpec& v = spec.variables[i];
    ReadScope item = ItemScope(context, "variables", i);
    if (!v.path.empty()) CheckVariable(v, has_base ? &spec.base : nullptr, seen, item);
  }
  CheckBounds(spec, context);
  LoadDispersion(spec, has_base, scope);
  ThrowIfIssues(context);
  SetAlgorithm(spec, spec.solver.algorithm);
  return spec;
}

OptimizationSpec LoadOptimization(const std::filesystem::path& file,
                                  const std::vector<std::string>& base_overrides,
                                  const std::string& algorithm) {
  return ParseOptimization(ReadInputFile(file, "optimization file"), file.string(), base_overrides,
                           algorithm);
}

}  // namespace sixdof
