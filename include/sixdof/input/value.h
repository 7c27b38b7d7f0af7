#pragma once
// The values a schema key accepts: the TOML shape (ValueKind), the checks on numbers
// (ValueCheck), and the value itself between the document tree and a spec struct
// (InputValue).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sixdof/input/document.h"

namespace sixdof {

/// The TOML shape of a key's value.
enum class ValueKind {
  kNumber,        ///< a float or an integer, as a double
  kInteger,       ///< an integer only
  kBool,          ///< true / false
  kString,        ///< a string, optionally one of a set
  kNumberList,    ///< an array of numbers
  kNumberGrid,    ///< a number, or (nested) arrays of numbers, flattened in order
  kNumberOrList,  ///< a number or an array of numbers (a one-element array when single)
  kStringList,    ///< an array of strings
  kStringOrList,  ///< a string or an array of strings
  kMatrix,        ///< an array of arrays of numbers (rows), e.g. a correlation matrix
  kScalar,        ///< any of number, integer, string, bool (open tables of options)
};

/// A value between the tree and a spec struct. std::monostate: not set (an optional key).
using InputValue =
    std::variant<std::monostate, double, std::int64_t, bool, std::string, std::vector<double>,
                 std::vector<std::string>, std::vector<std::vector<double>>>;

/// A condition on a number (each element of a list) that the reader applies.
struct ValueCheck {
  enum class Op { kFinite, kNotNan, kGreater, kAtLeast, kLess, kAtMost };
  Op op = Op::kFinite;
  double bound = 0.0;

  bool Holds(double value) const;
};

constexpr ValueCheck Finite() { return {ValueCheck::Op::kFinite, 0.0}; }
constexpr ValueCheck NotNan() { return {ValueCheck::Op::kNotNan, 0.0}; }
constexpr ValueCheck Greater(double bound) { return {ValueCheck::Op::kGreater, bound}; }
constexpr ValueCheck AtLeast(double bound) { return {ValueCheck::Op::kAtLeast, bound}; }
constexpr ValueCheck Less(double bound) { return {ValueCheck::Op::kLess, bound}; }
constexpr ValueCheck AtMost(double bound) { return {ValueCheck::Op::kAtMost, bound}; }

/// What a value must look like, for messages and FORMAT pages.
struct ValueRule {
  ValueKind kind = ValueKind::kNumber;
  std::string_view unit;                  ///< "kg", "m^3/s^2"; "" when dimensionless
  std::vector<std::string_view> allowed;  ///< kString: accepted values; empty = any string
  std::vector<ValueCheck> checks;
  std::int64_t integer_min = INT64_MIN;  ///< kInteger: the member type's range
  std::int64_t integer_max = INT64_MAX;
  /// Replaces the description from the kind ("a metric name", "a problem path").
  std::string_view description;

  /// "a number (kg)", "a finite number > 0", "an integer from 0 to 1000000", `one of "a",
  /// "b"`, "an array of numbers (m)", ...
  std::string Describe() const;
  /// The type column of a FORMAT page: "number", "integer", `"a"`, `"b"`, "array of numbers".
  std::string TypeName() const;
};

/// Converts a node to a value of `rule`: std::nullopt on success (with `out` set), else what
/// was expected (the rule's description, possibly with the offending element).
std::optional<std::string> ConvertNode(const InputNode& node, const ValueRule& rule,
                                       InputValue* out);

/// TOML text of a value for the resolved copies ("" for std::monostate). Lists on one line.
std::string FormatValue(const InputValue& value, ValueKind kind);

/// Equality for round-trip checks: doubles bit for bit, any two NaNs equal.
bool SameValue(const InputValue& a, const InputValue& b);

}  // namespace sixdof
