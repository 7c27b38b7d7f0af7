#pragma once
// Reading PROBLEM.toml into a ProblemSpec: TOML syntax, known sections and keys, value types,
// allowed strings, required keys, and `--set key.path=value` overrides. Physical checks are
// ValidateProblem's (problem/validate_problem.h): the CLI calls LoadProblem, then
// ValidateProblem, before anything is written.
//
// Every issue found is collected and thrown once, as one InputError whose InputIssues name
// the file, line, key path, value as written and what was expected; there are no partial
// results. The keys themselves come from the registry (problem/problem_schema.h), read by
// the generic reader of input/schema_reader.h.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/problem/problem_spec.h"

namespace sixdof {

struct InputNode;

/// Reads and parses `file` (see ParseProblem). A file that cannot be read is an InputError.
ProblemSpec LoadProblem(const std::filesystem::path& file,
                        const std::vector<std::string>& set_overrides = {});

/// Parses problem-file text. `source_name` is the file name used in messages, in
/// ProblemSpec::source_file, and (its stem) as the default problem.name.
///
/// `set_overrides` are the CLI's `--set` entries, "key.path=value", applied after the file and
/// before the required-key check, each replacing the file's value. The value is read as a TOML
/// value (1.5, 2, true, "text", [1, 2]); text that is not valid TOML is taken as a bare string
/// (`earth.model=sphere`). Issues of an override have key_path "--set key.path" and no file.
///
/// Fills ProblemSpec::source_lines with the line of every section and key read (0 for keys
/// set by an override). Throws InputError listing every issue.
ProblemSpec ParseProblem(std::string_view toml_text, const std::string& source_name,
                         const std::vector<std::string>& set_overrides = {});

/// Reads a problem from a table of an already parsed document (input/document.h): an inline
/// problem of another file kind, the optimization file's [base] or a fit flight's
/// [flight.base]. Line numbers are those of that file. `key_prefix` ("base.") makes the
/// file's key paths in messages what the user wrote; --set entries and
/// ProblemSpec::source_lines use the problem's own paths. Otherwise as ParseProblem.
ProblemSpec ReadProblemTree(const InputNode& table, const std::string& source_name,
                            const std::vector<std::string>& set_overrides,
                            const std::string& key_prefix);

}  // namespace sixdof
