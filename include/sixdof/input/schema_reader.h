#pragma once
// The generic reader: walks a document tree (input/document.h) by a schema
// (input/schema.h), storing values through the schema's accessors and collecting every issue
// in one format, `file:line: key.path = value: expected ...` (value as written), with
// nearest-name suggestions for unknown keys, sections and tables at any depth.
//
// A loader: ParseInputDocument -> ReadTable (root) -> ApplySetValue for each --set entry ->
// FinishTable (required keys, cross-field checks) -> throw InputError if any issue.

#include <optional>
#include <string>
#include <string_view>

#include "sixdof/input/document.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema.h"

namespace sixdof {

/// Reads the members of `table` into `object`: keys (type, allowed strings, checks),
/// sections, sub-table sections, arrays of tables (every item read, its required keys checked
/// and its schema's finish run), open tables and subtrees. Unknown names are issues with a
/// suggestion. Records the origin of every value in the context. The required keys and the
/// finish of `schema` itself are FinishTable's.
void ReadTable(const Schema& schema, const InputNode& table, void* object, ReadScope& scope);

/// Issues for required keys that were not given and arrays with too few tables, then
/// schema.finish (cross-field checks, derived defaults).
void FinishTable(const Schema& schema, void* object, ReadScope& scope);

/// What was expected instead of the unknown `name` under `parent` (paths relative to the
/// schema; `prefix` makes them display paths): the names allowed there and, when one is
/// close, "did you mean ...?". `rest` is what followed `name` in a dotted --set path.
std::string UnknownNameExpectation(const Schema& schema, std::string_view prefix,
                                   std::string_view parent, std::string_view name,
                                   std::string_view rest = "");

/// One `--set key.path=value` entry, split and trimmed.
struct SetEntry {
  std::string path;
  std::string raw;  ///< the value as given
};

/// Splits "key.path=value"; an entry without '=', or whose value spans lines, is an issue
/// ("--set ...", no file) and gives std::nullopt.
std::optional<SetEntry> SplitSetEntry(std::string_view entry, ReadContext& context);

/// Applies one --set entry to a key of `schema`: the value is read as a TOML value, or as a
/// bare string when it is not one or when the key takes a string. Issues are "--set path";
/// the origin is recorded with line 0.
void ApplySetValue(const Schema& schema, const SetEntry& entry, void* object, ReadScope& scope);

/// The expectation for a --set path that names no key of `schema`: the path is followed
/// through the sections (and into a table's own keys) to its first unknown name, then as
/// UnknownNameExpectation.
std::string UnknownSetPathExpectation(const Schema& schema, std::string_view path);

}  // namespace sixdof
