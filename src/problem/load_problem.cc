#include "sixdof/problem/load_problem.h"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/input/document.h"
#include "sixdof/input/input_file.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/table_paths.h"

namespace sixdof {
namespace {

/// Reads one problem (a document's table) and its overrides into a ProblemSpec, collecting
/// every issue: the file's in line order, then those of --set, then missing required keys.
class ProblemReader {
 public:
  ProblemReader(const std::string& source_name, std::string key_prefix)
      : context_(source_name), scope_(context_, std::move(key_prefix), 0) {
    spec_.source_file = source_name;
  }

  void Read(const InputNode& table) {
    ReadTable(ProblemSchema(), table, &spec_, scope_);
    auto& issues = context_.issues();
    std::stable_sort(issues.begin(), issues.end(),
                     [](const InputIssue& a, const InputIssue& b) { return a.line < b.line; });
  }

  void SyntaxIssue(InputIssue issue) {
    context_.AddIssue(std::move(issue));
    parse_failed_ = true;
  }

  /// Applies one "key.path=value" entry of --set.
  void ApplyOverride(std::string_view entry) {
    const std::optional<SetEntry> split = SplitSetEntry(entry, context_);
    if (!split) return;
    if (FindKey(split->path) == nullptr &&
        (IsTableScalarPath(split->path) || split->path.starts_with("motor[") ||
         split->path.starts_with("upper_stage["))) {
      ApplyScalarOverride(*split);
    } else {
      ApplySetValue(ProblemSchema(), *split, &spec_, scope_);
    }
  }

  /// Required keys and derived defaults; returns the spec or throws every issue.
  ProblemSpec Finish() {
    if (!parse_failed_) FinishTable(ProblemSchema(), &spec_, scope_);
    if (!context_.issues().empty()) throw InputError(std::move(context_.issues()));
    const std::string& prefix = scope_.prefix();
    for (const auto& [path, origin] : context_.origins()) {
      if (path.starts_with(prefix)) spec_.source_lines[path.substr(prefix.size())] = origin.line;
    }
    return std::move(spec_);
  }

 private:
  /// --set of "<table>.scale", "<table>.constant", "<table>.values[k]" or a numeric key of
  /// a [[motor]] or an [[upper_stage]] of the file, "motor[k].<key>", "upper_stage[k].<path>"
  /// (k from 1).
  void ApplyScalarOverride(const SetEntry& entry) {
    char* end = nullptr;
    const double value = std::strtod(entry.raw.c_str(), &end);
    if (entry.raw.empty() || end != entry.raw.c_str() + entry.raw.size()) {
      AddOverrideIssue(entry, "a number");
      return;
    }
    try {
      SetScalar(spec_, entry.path, value);
    } catch (const InputError& error) {
      AddOverrideIssue(entry, error.issues().front().expected);
    }
  }

  void AddOverrideIssue(const SetEntry& entry, std::string expected) {
    context_.AddIssue(InputIssue{"", "--set " + entry.path, 0, entry.raw, std::move(expected)});
  }

  ReadContext context_;
  ReadScope scope_;
  ProblemSpec spec_;
  bool parse_failed_ = false;
};

}  // namespace

ProblemSpec LoadProblem(const std::filesystem::path& file,
                        const std::vector<std::string>& set_overrides) {
  return ParseProblem(ReadInputFile(file, "problem file"), file.string(), set_overrides);
}

ProblemSpec ParseProblem(std::string_view toml_text, const std::string& source_name,
                         const std::vector<std::string>& set_overrides) {
  const InputDocument document = ParseInputDocument(toml_text, source_name);
  ProblemReader reader(source_name, "");
  if (document.syntax_issue) {
    reader.SyntaxIssue(*document.syntax_issue);
  } else {
    reader.Read(document.root);
  }
  for (const std::string& entry : set_overrides) reader.ApplyOverride(entry);
  return reader.Finish();
}

ProblemSpec ReadProblemTree(const InputNode& table, const std::string& source_name,
                            const std::vector<std::string>& set_overrides,
                            const std::string& key_prefix) {
  ProblemReader reader(source_name, key_prefix);
  reader.Read(table);
  for (const std::string& entry : set_overrides) reader.ApplyOverride(entry);
  return reader.Finish();
}

}  // namespace sixdof
