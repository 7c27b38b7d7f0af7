#include "sixdof/problem/problem_schema.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "problem/motor_schema.h"
#include "problem/upper_stage_schema.h"
#include "problem/problem_registry.h"
#include "problem/table_section_schema.h"
#include "problem/weather_schema.h"
#include "sixdof/core/error.h"
#include "sixdof/input/read_context.h"
#include "sixdof/input/schema_builders.h"
#include "sixdof/problem/table_paths.h"

namespace sixdof {
namespace {

[[noreturn]] void ThrowScalarPathError(std::string_view path, std::string value,
                                       std::string expected) {
  throw InputError(InputIssue{"", std::string(path), 0, std::move(value), std::move(expected)});
}

/// The registry entry of a numeric scalar path; throws InputError otherwise.
const KeyInfo& NumericKey(std::string_view path, const std::string& value_text) {
  const KeyInfo* key = FindKey(path);
  if (key == nullptr) {
    std::string expected = "a numeric problem key";
    const auto paths = NumericScalarPaths();
    if (auto near = NearestName(path, paths)) {
      expected += "; did you mean " + std::string(*near) + "?";
    }
    ThrowScalarPathError(path, value_text, expected);
  }
  if (!key->IsNumericScalar()) {
    ThrowScalarPathError(
        path, value_text,
        "a numeric problem key (" + std::string(path) + " takes " + DescribeExpected(*key) + ")");
  }
  return *key;
}

/// "<key>[k]" of a number-list key (wind.speed_mps_table[2]): the key and k.
std::optional<std::pair<const KeyInfo*, std::size_t>> ListElement(std::string_view path) {
  const std::size_t open = path.find('[');
  if (open == std::string_view::npos || path.back() != ']' || open + 2 > path.size() - 1) {
    return std::nullopt;
  }
  const KeyInfo* key = FindKey(path.substr(0, open));
  if (key == nullptr || key->rule.kind != ValueKind::kNumberList) return std::nullopt;
  std::size_t k = 0;
  for (const char c : path.substr(open + 1, path.size() - open - 2)) {
    if (c < '0' || c > '9' || k > 100'000'000) return std::nullopt;
    k = 10 * k + static_cast<std::size_t>(c - '0');
  }
  return std::pair{key, k};
}

/// "<name>[k].<rest>" (k from 1, as the reader names the tables): k and rest (k not checked).
std::optional<std::pair<std::size_t, std::string_view>> ArrayItemPath(std::string_view path,
                                                                       std::string_view name) {
  if (!path.starts_with(name) || path.size() <= name.size() || path[name.size()] != '[') {
    return std::nullopt;
  }
  const std::size_t open = name.size() + 1;
  const std::size_t close = path.find("].", open);
  if (close == std::string_view::npos || close == open) return std::nullopt;
  std::size_t k = 0;
  for (const char c : path.substr(open, close - open)) {
    if (c < '0' || c > '9' || k > 100'000) return std::nullopt;
    k = 10 * k + static_cast<std::size_t>(c - '0');
  }
  return std::pair{k, path.substr(close + 2)};
}

/// A numeric scalar key of an array item: "motor[k].<key>" of [[motor]],
/// "upper_stage[k].<key>" of [[upper_stage]] ("upper_stage[2].vehicle.mass_kg"); or a table
/// scalar of an upper stage ("upper_stage[1].aero.cx.scale": key nullptr, `rest` the path).
struct ItemScalar {
  const SchemaKey* key = nullptr;
  std::size_t k = 0;
  bool upper_stage = false;
  std::string_view rest;
};

std::optional<ItemScalar> ItemElement(std::string_view path) {
  for (const bool upper : {false, true}) {
    const auto item = ArrayItemPath(path, upper ? "upper_stage" : "motor");
    if (!item) continue;
    if (upper && IsTableScalarPath(item->second) && item->second.starts_with("aero.")) {
      return ItemScalar{nullptr, item->first, true, item->second};
    }
    const SchemaKey* key = (upper ? UpperStageSchema() : MotorSchema()).FindKey(item->second);
    if (key == nullptr || !key->IsNumericScalar() || key->get == nullptr) return std::nullopt;
    return ItemScalar{key, item->first, upper, item->second};
  }
  return std::nullopt;
}

/// The element of an ItemElement path, checked to exist.
template <class Items>
auto& ItemOf(Items& items, std::string_view table, std::string_view path, std::size_t k,
             const std::string& value_text) {
  if (k < 1 || k > items.size()) {
    ThrowScalarPathError(path, value_text,
                         "a [[" + std::string(table) + "]] of the problem, which has " +
                             std::to_string(items.size()) + " (numbered from 1)");
  }
  return items[k - 1];
}

template <class Spec>
auto* ItemObject(Spec& spec, const ItemScalar& item, std::string_view path,
                 const std::string& value_text) {
  using Object = std::conditional_t<std::is_const_v<Spec>, const void, void>;
  if (item.upper_stage) {
    return static_cast<Object*>(
        &ItemOf(spec.upper_stages, "upper_stage", path, item.k, value_text));
  }
  return static_cast<Object*>(&ItemOf(spec.motors, "motor", path, item.k, value_text));
}

/// The list of a list-element path, its element checked to exist.
std::vector<double> ListOf(const ProblemSpec& spec, std::string_view path, const KeyInfo& key,
                           std::size_t k, const std::string& value_text) {
  std::vector<double> list = std::get<std::vector<double>>(key.get(&spec));
  if (k >= list.size()) {
    ThrowScalarPathError(path, value_text,
                         "an element of " + key.path + ", which has " +
                             std::to_string(list.size()) + " (indices from 0)");
  }
  return list;
}

/// The wind table's file read into its arrays; problem.name defaults to the stem of the file
/// it was read from.
void FinishProblem(void* object, ReadScope& scope) {
  ProblemSpec& spec = *static_cast<ProblemSpec*>(object);
  ReadWindFile(spec, scope);
  if (scope.Given("problem.name")) return;
  spec.problem.name = std::filesystem::path(scope.context().file()).stem().string();
}

}  // namespace

const Schema& ProblemSchema() {
  static const Schema schema = [] {
    std::vector<SchemaTable> tables = ProblemTableSections();
    tables.push_back(SoundingSection());
    tables.push_back(ArrayOf<&ProblemSpec::motors>(
        "motor", MotorSchema(), "a solid rocket motor: thrust curve, propellant, grains"));
    tables.push_back(ArrayOf<&ProblemSpec::upper_stages>(
        "upper_stage", UpperStageSchema(),
        "the vehicle after a stage separation: its structure, aerodynamics and timing"));
    return SchemaOf<ProblemSpec>("problem", ProblemRegistryKeys(), std::move(tables),
                                 &FinishProblem);
  }();
  return schema;
}

const std::vector<KeyInfo>& ProblemKeys() { return ProblemSchema().keys; }

const KeyInfo* FindKey(std::string_view path) { return ProblemSchema().FindKey(path); }

std::vector<std::string_view> ProblemSections() { return ProblemSchema().Sections(); }

std::vector<std::string_view> SectionKeyNames(std::string_view section) {
  if (section.empty()) return {};
  return ProblemSchema().KeyNames(section);
}

std::vector<std::string_view> NumericScalarPaths() {
  std::vector<std::string_view> paths;
  for (const KeyInfo& key : ProblemKeys()) {
    if (key.IsNumericScalar()) paths.push_back(key.path);
  }
  return paths;
}

bool IsRealScalarPath(std::string_view path) {
  if (IsTableScalarPath(path) || ListElement(path)) return true;
  if (const auto item = ItemElement(path)) {
    return item->key == nullptr || item->key->rule.kind == ValueKind::kNumber;
  }
  const KeyInfo* key = FindKey(path);
  return key != nullptr && key->rule.kind == ValueKind::kNumber;
}

std::optional<double> GetScalar(const ProblemSpec& spec, std::string_view path) {
  if (IsTableScalarPath(path)) return GetTableScalar(spec, path);
  if (const auto element = ListElement(path)) {
    return ListOf(spec, path, *element->first, element->second, "")[element->second];
  }
  const auto item = ItemElement(path);
  if (item && item->key == nullptr) {
    return GetTableScalar(ItemOf(spec.upper_stages, "upper_stage", path, item->k, ""),
                          item->rest);
  }
  const InputValue value = item ? item->key->get(ItemObject(spec, *item, path, ""))
                                : NumericKey(path, "").get(&spec);
  if (const auto* number = std::get_if<double>(&value)) return *number;
  if (const auto* integer = std::get_if<std::int64_t>(&value)) {
    return static_cast<double>(*integer);
  }
  return std::nullopt;  // an optional key that is not set
}

void SetScalar(ProblemSpec& spec, std::string_view path, double value) {
  if (IsTableScalarPath(path)) {
    SetTableScalar(spec, path, value);
    return;
  }
  const std::string value_text = FormatDouble(value);
  if (const auto element = ListElement(path)) {
    std::vector<double> list =
        ListOf(spec, path, *element->first, element->second, value_text);
    list[element->second] = value;
    element->first->set(&spec, list);
    return;
  }
  const auto item = ItemElement(path);
  if (item && item->key == nullptr) {
    UpperStageSpec& stage = ItemOf(spec.upper_stages, "upper_stage", path, item->k, value_text);
    try {
      SetTableScalar(stage, item->rest, value);
    } catch (const InputError& e) {
      InputIssue issue = e.issues().front();
      ThrowScalarPathError(path, value_text, issue.expected);
    }
    return;
  }
  const KeyInfo& key = item ? *item->key : NumericKey(path, value_text);
  void* object = item ? ItemObject(spec, *item, path, value_text) : static_cast<void*>(&spec);
  if (key.rule.kind == ValueKind::kNumber) {
    key.set(object, value);
    return;
  }
  // [-2^31, 2^31) and [-2^63, 2^63) are exact in double.
  const double low = static_cast<double>(key.rule.integer_min);
  const double high = -low;
  if (!std::isfinite(value) || value != std::trunc(value) || value < low || value >= high) {
    ThrowScalarPathError(path, value_text,
                         "an integer from " + std::to_string(key.rule.integer_min) + " to " +
                             std::to_string(key.rule.integer_max));
  }
  key.set(object, static_cast<std::int64_t>(value));
}

std::string DescribeExpected(const KeyInfo& key) { return key.rule.Describe(); }

std::string FormatFieldValue(const ProblemSpec& spec, const KeyInfo& key) {
  if (key.get == nullptr) return "";  // an input-only key (wind.file): never written
  return FormatValue(key.get(&spec), key.rule.kind);
}

std::vector<std::string_view> DifferingKeys(const ProblemSpec& a, const ProblemSpec& b) {
  std::vector<std::string_view> differing;
  for (const KeyInfo& key : ProblemKeys()) {
    if (key.get != nullptr && !SameValue(key.get(&a), key.get(&b))) differing.push_back(key.path);
  }
  return differing;
}

}  // namespace sixdof
