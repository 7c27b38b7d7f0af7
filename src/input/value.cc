#include "sixdof/input/value.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

std::string Bound(double value) {
  if (value == std::trunc(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  return FormatDouble(value);
}

std::string Quoted(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i > 0 ? ", " : "") + QuoteTomlString(names[i]);
  }
  return text;
}

bool SameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool SameList(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), SameDouble);
}

/// Appends the numbers of a number or nested arrays of numbers; false on anything else.
bool Flatten(const InputNode& node, std::vector<double>* out) {
  if (node.IsArray()) {
    for (const InputNode& item : node.items) {
      if (!Flatten(item, out)) return false;
    }
    return true;
  }
  if (!node.IsNumber()) return false;
  out->push_back(node.Number());
  return true;
}

/// The numbers of a flat array; the index of the first non-number in *bad otherwise.
bool NumberArray(const InputNode& node, std::vector<double>* out, std::size_t* bad) {
  if (!node.IsArray()) return false;
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    if (!node.items[i].IsNumber()) {
      *bad = i;
      return false;
    }
    out->push_back(node.items[i].Number());
  }
  return true;
}

bool StringArray(const InputNode& node, std::vector<std::string>* out) {
  if (!node.IsArray()) return false;
  for (const InputNode& item : node.items) {
    if (item.kind != NodeKind::kString) return false;
    out->push_back(item.string_value);
  }
  return true;
}

std::optional<InputValue> ConvertShape(const InputNode& node, const ValueRule& rule,
                                       std::string* detail) {
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::size_t bad = SIZE_MAX;
  switch (rule.kind) {
    case ValueKind::kNumber:
      if (node.IsNumber()) return node.Number();
      return std::nullopt;
    case ValueKind::kInteger:
      if (node.kind == NodeKind::kInteger) return node.integer_value;
      return std::nullopt;
    case ValueKind::kBool:
      if (node.kind == NodeKind::kBoolean) return node.bool_value;
      return std::nullopt;
    case ValueKind::kString:
      if (node.kind == NodeKind::kString) return node.string_value;
      return std::nullopt;
    case ValueKind::kNumberOrList:
      if (node.IsNumber()) return std::vector<double>{node.Number()};
      [[fallthrough]];
    case ValueKind::kNumberList:
      if (NumberArray(node, &numbers, &bad)) return numbers;
      if (bad != SIZE_MAX) *detail = "; element " + std::to_string(bad) + " is not a number";
      return std::nullopt;
    case ValueKind::kNumberGrid:
      if (Flatten(node, &numbers)) return numbers;
      return std::nullopt;
    case ValueKind::kStringOrList:
      if (node.kind == NodeKind::kString) return std::vector<std::string>{node.string_value};
      [[fallthrough]];
    case ValueKind::kStringList:
      if (StringArray(node, &strings)) return strings;
      return std::nullopt;
    case ValueKind::kMatrix: {
      if (!node.IsArray()) return std::nullopt;
      std::vector<std::vector<double>> rows;
      for (const InputNode& row : node.items) {
        std::vector<double> values;
        if (!NumberArray(row, &values, &bad)) return std::nullopt;
        rows.push_back(std::move(values));
      }
      return rows;
    }
    case ValueKind::kScalar:
      if (node.kind == NodeKind::kInteger) return node.integer_value;
      if (node.kind == NodeKind::kFloat) return node.float_value;
      if (node.kind == NodeKind::kString) return node.string_value;
      if (node.kind == NodeKind::kBoolean) return node.bool_value;
      return std::nullopt;
  }
  return std::nullopt;
}

/// Every number of a value, for the checks.
std::vector<double> NumbersOf(const InputValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return {*d};
  if (const auto* i = std::get_if<std::int64_t>(&value)) return {static_cast<double>(*i)};
  if (const auto* list = std::get_if<std::vector<double>>(&value)) return *list;
  std::vector<double> all;
  if (const auto* rows = std::get_if<std::vector<std::vector<double>>>(&value)) {
    for (const auto& row : *rows) all.insert(all.end(), row.begin(), row.end());
  }
  return all;
}

}  // namespace

bool ValueCheck::Holds(double value) const {
  switch (op) {
    case Op::kFinite:
      return std::isfinite(value);
    case Op::kNotNan:
      return !std::isnan(value);
    case Op::kGreater:
      return value > bound;
    case Op::kAtLeast:
      return value >= bound;
    case Op::kLess:
      return value < bound;
    case Op::kAtMost:
      return value <= bound;
  }
  return false;
}

std::string ValueRule::Describe() const {
  if (!description.empty()) return std::string(description);
  bool finite = false, not_nan = false;
  std::optional<double> at_least, at_most;
  std::string comparisons;
  for (const ValueCheck& check : checks) {
    finite |= check.op == ValueCheck::Op::kFinite;
    not_nan |= check.op == ValueCheck::Op::kNotNan;
    if (check.op == ValueCheck::Op::kAtLeast) at_least = check.bound;
    if (check.op == ValueCheck::Op::kAtMost) at_most = check.bound;
    if (check.op == ValueCheck::Op::kGreater) comparisons += " > " + Bound(check.bound);
    if (check.op == ValueCheck::Op::kLess) comparisons += " < " + Bound(check.bound);
  }
  if (at_least && at_most) {
    comparisons += " from " + Bound(*at_least) + " to " + Bound(*at_most);
  } else {
    if (at_least) comparisons += " >= " + Bound(*at_least);
    if (at_most) comparisons += " <= " + Bound(*at_most);
  }
  const std::string number = finite ? "finite number" : "number";
  const std::string unit_text = unit.empty() ? "" : " (" + std::string(unit) + ")";
  // Any comparison excludes nan already.
  const std::string nan_text = not_nan && !finite && comparisons.empty() ? " other than nan" : "";
  switch (kind) {
    case ValueKind::kNumber:
      return "a " + number + nan_text + comparisons + unit_text;
    case ValueKind::kInteger:
      return "an integer" + comparisons;
    case ValueKind::kBool:
      return "true or false";
    case ValueKind::kString:
      return allowed.empty() ? "a string" : "one of " + Quoted(allowed);
    case ValueKind::kNumberList:
      return "an array of " + number + "s" + comparisons + unit_text;
    case ValueKind::kNumberGrid:
      return "an array (or nested arrays) of " + number + "s" + comparisons + unit_text;
    case ValueKind::kNumberOrList:
      return "a " + number + " or an array of " + number + "s" + comparisons + unit_text;
    case ValueKind::kStringList:
      return "an array of strings";
    case ValueKind::kStringOrList:
      return "a string or an array of strings";
    case ValueKind::kMatrix:
      return "an array of rows, each an array of " + number + "s" + comparisons;
    case ValueKind::kScalar:
      return "a number, an integer, a string or true/false";
  }
  return "a value";
}

std::string ValueRule::TypeName() const {
  switch (kind) {
    case ValueKind::kNumber:
      return "number";
    case ValueKind::kInteger:
      return "integer";
    case ValueKind::kBool:
      return "bool";
    case ValueKind::kString:
      return allowed.empty() ? "string" : [&] {
        std::string text;
        for (std::size_t i = 0; i < allowed.size(); ++i) {
          text += (i > 0 ? ", `" : "`") + QuoteTomlString(allowed[i]) + "`";
        }
        return text;
      }();
    case ValueKind::kNumberList:
      return "array of numbers";
    case ValueKind::kNumberGrid:
      return "array (or nested arrays) of numbers";
    case ValueKind::kNumberOrList:
      return "number or array of numbers";
    case ValueKind::kStringList:
      return "array of strings";
    case ValueKind::kStringOrList:
      return "string or array of strings";
    case ValueKind::kMatrix:
      return "array of arrays of numbers";
    case ValueKind::kScalar:
      return "number, integer, string or bool";
  }
  return "value";
}

std::optional<std::string> ConvertNode(const InputNode& node, const ValueRule& rule,
                                       InputValue* out) {
  std::string detail;
  std::optional<InputValue> value = ConvertShape(node, rule, &detail);
  if (!value) return rule.Describe() + detail;
  if (const auto* text = std::get_if<std::string>(&*value);
      text != nullptr && !rule.allowed.empty() &&
      std::find(rule.allowed.begin(), rule.allowed.end(), *text) == rule.allowed.end()) {
    return rule.Describe();
  }
  for (const double number : NumbersOf(*value)) {
    for (const ValueCheck& check : rule.checks) {
      if (!check.Holds(number)) return rule.Describe();
    }
  }
  if (const auto* integer = std::get_if<std::int64_t>(&*value);
      integer != nullptr && rule.kind == ValueKind::kInteger &&
      (*integer < rule.integer_min || *integer > rule.integer_max)) {
    return "an integer from " + std::to_string(rule.integer_min) + " to " +
           std::to_string(rule.integer_max);
  }
  *out = std::move(*value);
  return std::nullopt;
}

std::string FormatValue(const InputValue& value, ValueKind kind) {
  struct Formatter {
    ValueKind kind;
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(double v) const { return FormatDouble(v); }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return QuoteTomlString(v); }
    std::string operator()(const std::vector<double>& v) const {
      if (kind == ValueKind::kNumberOrList && v.size() == 1) return FormatDouble(v.front());
      return FormatDoubleList(v);
    }
    std::string operator()(const std::vector<std::string>& v) const {
      if (kind == ValueKind::kStringOrList && v.size() == 1) return QuoteTomlString(v.front());
      std::string text = "[";
      for (std::size_t i = 0; i < v.size(); ++i)
        text += (i > 0 ? ", " : "") + QuoteTomlString(v[i]);
      return text + "]";
    }
    std::string operator()(const std::vector<std::vector<double>>& rows) const {
      std::string text = "[";
      for (std::size_t i = 0; i < rows.size(); ++i) {
        text += (i > 0 ? ", " : "") + FormatDoubleList(rows[i]);
      }
      return text + "]";
    }
  };
  return std::visit(Formatter{kind}, value);
}

bool SameValue(const InputValue& a, const InputValue& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<double>(&a)) return SameDouble(*x, std::get<double>(b));
  if (const auto* x = std::get_if<std::vector<double>>(&a)) {
    return SameList(*x, std::get<std::vector<double>>(b));
  }
  if (const auto* x = std::get_if<std::vector<std::vector<double>>>(&a)) {
    const auto& y = std::get<std::vector<std::vector<double>>>(b);
    return std::equal(x->begin(), x->end(), y.begin(), y.end(), SameList);
  }
  return a == b;
}

}  // namespace sixdof
