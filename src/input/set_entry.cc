// `--set key.path=value`: one value of the command line into a key of a schema.

#include <string>

#include "sixdof/input/schema_reader.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

void AddSetIssue(ReadContext& context, std::string_view path, std::string value,
                 std::string expected) {
  context.AddIssue(InputIssue{"", std::string(kSetIssuePrefix) + std::string(path), 0, std::move(value),
                              std::move(expected)});
}

/// The value of an entry as a node: TOML when it is one value, else a bare string.
InputNode SetValueNode(const std::string& raw, const SchemaKey& key) {
  std::optional<InputNode> node = ParseInputValue(raw);
  if (!node || (key.rule.kind == ValueKind::kString && node->kind != NodeKind::kString)) {
    node = InputNode{};
    node->kind = NodeKind::kString;
    node->string_value = raw;
  }
  node->text = raw;
  return *node;
}

}  // namespace

std::optional<SetEntry> SplitSetEntry(std::string_view entry, ReadContext& context) {
  const auto equals = entry.find('=');
  if (equals == std::string_view::npos) {
    AddSetIssue(context, TrimBlanks(entry), "", "key.path=value");
    return std::nullopt;
  }
  SetEntry split{std::string(TrimBlanks(entry.substr(0, equals))),
                 std::string(TrimBlanks(entry.substr(equals + 1)))};
  if (split.raw.find_first_of("\r\n") != std::string::npos) {
    AddSetIssue(context, split.path, split.raw,
                "a value on one line (one TOML value, or a bare string)");
    return std::nullopt;
  }
  return split;
}

void ApplySetValue(const Schema& schema, const SetEntry& entry, void* object, ReadScope& scope) {
  ReadContext& context = scope.context();
  const SchemaKey* key = schema.FindKey(entry.path);
  if (key == nullptr || key->set == nullptr) {
    AddSetIssue(context, entry.path, entry.raw, UnknownSetPathExpectation(schema, entry.path));
    return;
  }
  InputValue value;
  if (auto expected = ConvertNode(SetValueNode(entry.raw, *key), key->rule, &value)) {
    AddSetIssue(context, entry.path, entry.raw, std::move(*expected));
    return;
  }
  if (std::string expected = key->set(object, value); !expected.empty()) {
    AddSetIssue(context, entry.path, entry.raw, std::move(expected));
    return;
  }
  context.Record(scope.Path(entry.path), {0, entry.raw});
}

}  // namespace sixdof
