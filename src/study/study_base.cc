#include "study/study_base.h"

#include "sixdof/core/error.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/nearest_name.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"

namespace sixdof {

bool LoadStudyBase(std::string_view section, const InputNode* inline_base,
                   const std::vector<std::string>& overrides, std::string* base_source,
                   ProblemSpec* out, ReadScope& scope) {
  const std::string& file = scope.context().file();
  const std::string key = std::string(section) + ".problem";
  const bool file_given = scope.Given(key);
  std::optional<ProblemSpec> base;
  try {
    if (file_given && inline_base != nullptr) {
      scope.Issue(key, "either " + key + " or an inline [base] problem, not both");
    } else if (file_given) {
      const ResolvedReference reference = ResolveInputReference(file, *base_source);
      *base_source = reference.path.string();
      if (reference.refused) {
        scope.Issue(key, *reference.refused);
      } else {
        base = LoadProblem(reference.path, overrides);
      }
    } else if (inline_base != nullptr) {
      *base_source = file + " [base]";
      base = ReadProblemTree(*inline_base, file, overrides, "base.");
    } else if (scope.Given(section)) {
      scope.IssueAt(scope.LineOf(section), key, "",
                    "the base problem: problem = \"file.toml\" or an inline [base] table; "
                    "required");
    }
    if (base && file_given) ValidateProblem(*base);
    if (base && !file_given) ValidateProblemTree(*base, "base.");
  } catch (const InputError& error) {
    for (const InputIssue& issue : error.issues()) scope.context().AddIssue(issue);
    return false;
  }
  if (!base) return false;
  *out = std::move(*base);
  return true;
}

std::optional<double> BasePathValue(const ProblemSpec& base, const std::string& path,
                                    ReadScope& item, std::string_view key) {
  try {
    return GetScalar(base, path).value_or(0.0);  // an optional key that is not set
  } catch (const InputError& error) {
    std::string expected =
        "a numeric scalar path of the problem (the --set paths), e.g. aero.fin_cant_deg, "
        "initial.p_radps, aero.cldelta.constant";
    // A known path with a bad index (values[99], speed_mps_table[7]) says which.
    const std::string& why = error.issues().front().expected;
    if (path.find('[') != std::string::npos && why.find("an element") == 0) expected = why;
    if (const auto near = NearestName(path, NumericScalarPaths())) {
      expected += "; did you mean " + std::string(*near) + "?";
    }
    item.Issue(key, expected);
    return std::nullopt;
  }
}

}  // namespace sixdof
