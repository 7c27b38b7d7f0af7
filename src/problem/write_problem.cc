#include "sixdof/problem/write_problem.h"

#include <string_view>

#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/problem_schema.h"

namespace sixdof {

std::string FormatResolvedProblem(const ProblemSpec& spec) {
  std::string text = FormatCommentLine("Resolved problem: every key after defaults and --set.");
  if (!spec.source_file.empty()) text += FormatCommentLine("Read from " + spec.source_file);
  return text + FormatSchemaTables(ProblemSchema(), &spec);
}

}  // namespace sixdof
