#include "sixdof/input/stored_values.h"

#include <algorithm>
#include <cmath>

#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

void CheckNumbers(const SchemaKey& key, const InputValue& value,
                  std::vector<StoredValueProblem>& out) {
  if (const auto* number = std::get_if<double>(&value)) {
    if (!std::isfinite(*number))
      out.push_back({key.path, FormatDouble(*number), "a finite number"});
    return;
  }
  const auto* list = std::get_if<std::vector<double>>(&value);
  if (list == nullptr) return;
  const auto bad =
      std::find_if(list->begin(), list->end(), [](double v) { return !std::isfinite(v); });
  if (bad == list->end()) return;
  out.push_back({key.path, FormatDoubleList(*list),
                 "finite numbers; element " + std::to_string(bad - list->begin()) + " is " +
                     FormatDouble(*bad)});
}

void CheckString(const SchemaKey& key, const InputValue& value,
                 std::vector<StoredValueProblem>& out) {
  const auto* text = std::get_if<std::string>(&value);
  const auto& allowed = key.rule.allowed;
  if (text == nullptr || allowed.empty() ||
      std::find(allowed.begin(), allowed.end(), *text) != allowed.end()) {
    return;
  }
  out.push_back({key.path, QuoteTomlString(*text), key.rule.Describe()});
}

}  // namespace

std::vector<StoredValueProblem> CheckStoredValues(const Schema& schema, const void* object) {
  std::vector<StoredValueProblem> numbers, strings;
  for (const SchemaKey& key : schema.keys) {
    if (key.get == nullptr) continue;
    const InputValue value = key.get(object);
    CheckNumbers(key, value, numbers);
    CheckString(key, value, strings);
  }
  numbers.insert(numbers.end(), strings.begin(), strings.end());
  return numbers;
}

}  // namespace sixdof
