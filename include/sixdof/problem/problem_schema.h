#pragma once
// The one registry of problem-file keys, a Schema of the input machinery (input/schema.h).
// Every key of PROBLEM.toml is one entry: its dotted path ("vehicle.mass_kg", which is also
// "section.member" of ProblemSpec), its value rule (kind, unit, allowed strings), a one-line
// doc, whether it is required, and an accessor to the ProblemSpec member; the table sections
// ([aero.cx], ...) are tables of it. The loader, the validator, the writer of
// problem.resolved.toml, `--set`, the optimizer and the fit all go through it, so adding a
// key is one line in problem_registry.cc (and `problems/FORMAT.md` regenerated, see
// input/format_page.h).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/input/nearest_name.h"
#include "sixdof/input/schema.h"
#include "sixdof/input/value_text.h"
#include "sixdof/problem/problem_spec.h"

namespace sixdof {

/// One key of the problem file (accessors take a ProblemSpec).
using KeyInfo = SchemaKey;

/// The problem file's schema: every key and table section. Its `finish` defaults
/// problem.name to the file's stem.
const Schema& ProblemSchema();

/// Every key, sections in the order of ProblemSpec and keys in member order.
const std::vector<KeyInfo>& ProblemKeys();

/// The key with this dotted path, or nullptr.
const KeyInfo* FindKey(std::string_view path);

/// Section names ("problem", "earth", ...) in the order of ProblemSpec.
std::vector<std::string_view> ProblemSections();

/// Names of the keys of one section ("mass_kg", ...) in member order; empty if unknown.
std::vector<std::string_view> SectionKeyNames(std::string_view section);

/// Paths of every numeric scalar key (number or integer, optional or not): what GetScalar,
/// SetScalar, `--set`, the optimizer and the fit can address.
std::vector<std::string_view> NumericScalarPaths();

/// A real-valued path: a number key (not an integer) or a table scalar ("<table>.scale",
/// "<table>.constant", "<table>.values[k]"): what a fit can estimate.
bool IsRealScalarPath(std::string_view path);

/// Besides the numeric keys and the table scalars, one element of a number-list key is a
/// scalar path: "<key>[k]", k from 0 (wind.speed_mps_table[2], wind.east_mps_table[0]).
///
/// The value of a numeric scalar key; std::nullopt for an optional key that is not set.
/// Throws InputError for an unknown or non-numeric path.
std::optional<double> GetScalar(const ProblemSpec& spec, std::string_view path);

/// Sets a numeric scalar key (an optional key becomes set). Throws InputError for an unknown
/// or non-numeric path, or for a non-integral or out-of-range value of an integer key.
void SetScalar(ProblemSpec& spec, std::string_view path, double value);

/// What a value of this key must look like, for messages: "a number (kg)", "an integer",
/// `one of "wgs84", "sphere"`, "an array of numbers (m)", ...
std::string DescribeExpected(const KeyInfo& key);

/// TOML text of a key's current value ("14.59", "true", "\"wgs84\"", "[0.0, 1.0]"); "" for
/// an optional key that is not set.
std::string FormatFieldValue(const ProblemSpec& spec, const KeyInfo& key);

/// Paths of the keys whose values differ between a and b (doubles compared bit for bit, any
/// two NaNs equal); table sections are not compared (DifferingPaths of input/schema_writer.h
/// with ProblemSchema() compares them too). Empty: equal as far as the keys can tell.
std::vector<std::string_view> DifferingKeys(const ProblemSpec& a, const ProblemSpec& b);

}  // namespace sixdof
