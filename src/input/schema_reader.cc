#include "sixdof/input/schema_reader.h"

#include <algorithm>
#include <string>

#include "sixdof/input/nearest_name.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

std::string Join(std::string_view parent, std::string_view name) {
  return parent.empty() ? std::string(name) : std::string(parent) + "." + std::string(name);
}

void ReadMembers(const Schema& schema, const InputNode& table, std::string_view parent,
                 void* object, ReadScope& scope);

void ReadKey(const SchemaKey& key, const InputMember& member, void* object, ReadScope& scope) {
  scope.context().Record(scope.Path(key.path), {member.line, member.value.text});
  InputValue value;
  if (const auto expected = ConvertNode(member.value, key.rule, &value)) {
    scope.IssueAt(member.line, key.path, member.value.text, *expected);
    return;
  }
  if (std::string expected = key.set(object, value); !expected.empty()) {
    scope.IssueAt(member.line, key.path, member.value.text, std::move(expected));
  }
}

/// A table where one is required; else an issue naming what was expected.
bool RequireTable(const InputMember& member, const std::string& path, std::string expected,
                  ReadScope& scope) {
  if (member.value.IsTable()) return true;
  scope.IssueAt(member.line, path, member.value.text, std::move(expected));
  return false;
}

void ReadSection(const SchemaTable& table, const InputMember& member, void* object,
                 ReadScope& scope) {
  if (!RequireTable(member, table.path, "a table " + table.Header(scope.prefix()), scope)) return;
  ReadScope inner(scope.context(), scope.Path(table.path) + ".", member.line);
  const std::size_t issues_before = scope.context().issues().size();
  void* section = table.open(object, table, inner);
  ReadTable(*table.schema, member.value, section, inner);
  FinishTable(*table.schema, section, inner);
  // Closing (a table file read, a table built) needs keys that read cleanly.
  if (table.close != nullptr && scope.context().issues().size() == issues_before) {
    table.close(object, table, inner);
  }
}

void ReadItem(const SchemaTable& table, const InputNode& node, const std::string& prefix,
              void* object, ReadScope& scope) {
  scope.context().Record(prefix.substr(0, prefix.size() - 1), {node.line, node.text});
  ReadScope inner(scope.context(), prefix, node.line);
  void* item = table.append(object);
  ReadTable(*table.schema, node, item, inner);
  FinishTable(*table.schema, item, inner);
}

void ReadArray(const SchemaTable& table, const InputMember& member, void* object,
               ReadScope& scope) {
  const InputNode& node = member.value;
  const std::string base = scope.Path(table.path);
  if (table.single_table && node.IsTable()) {
    ReadItem(table, node, base + ".", object, scope);
  } else if (node.IsArrayOfTables()) {
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      ReadItem(table, node.items[i], base + "[" + std::to_string(i + 1) + "].", object, scope);
    }
  } else {
    scope.IssueAt(member.line, table.path, node.text,
                  table.single_table ? Concat({"[", TomlPath(base), "] or ",
                                               table.Header(scope.prefix()), " tables"})
                                     : "an array of tables " + table.Header(scope.prefix()));
  }
}

void ReadOpen(const SchemaTable& table, const InputMember& member, void* object, ReadScope& scope) {
  if (!RequireTable(member, table.path, "a table " + table.Header(scope.prefix()), scope)) return;
  const std::vector<std::string_view> names =
      table.names != nullptr ? table.names() : std::vector<std::string_view>();
  for (const InputMember& entry : member.value.members) {
    const std::string path = Join(table.path, entry.key);
    scope.context().Record(scope.Path(path), {entry.line, entry.value.text});
    if (table.names != nullptr && std::find(names.begin(), names.end(), entry.key) == names.end()) {
      std::string expected(table.names_doc);
      if (const auto near = NearestName(entry.key, names)) {
        expected += "; did you mean " + scope.Path(Join(table.path, *near)) + "?";
      }
      scope.IssueAt(entry.line, path, entry.value.text, expected);
      continue;
    }
    InputValue value;
    std::optional<std::string> expected = ConvertNode(entry.value, table.value, &value);
    if (!expected) {
      std::string refused = table.set_entry(object, entry.key, value, entry.line);
      if (!refused.empty()) expected = std::move(refused);
    }
    if (expected) scope.IssueAt(entry.line, path, entry.value.text, *expected);
  }
}

void ReadSubtree(const SchemaTable& table, const InputMember& member, void* object,
                 ReadScope& scope) {
  if (!RequireTable(member, table.path, "a table " + table.Header(scope.prefix()), scope)) return;
  ReadScope inner(scope.context(), scope.Path(table.path) + ".", member.line);
  table.read(object, member.value, inner);
}

void ReadTableMember(const SchemaTable& table, const InputMember& member, void* object,
                     ReadScope& scope) {
  scope.context().Record(scope.Path(table.path), {member.line, member.value.text});
  switch (table.kind) {
    case TableKind::kSection:
      return ReadSection(table, member, object, scope);
    case TableKind::kArray:
      return ReadArray(table, member, object, scope);
    case TableKind::kOpen:
      return ReadOpen(table, member, object, scope);
    case TableKind::kSubtree:
      return ReadSubtree(table, member, object, scope);
  }
}

void ReadMembers(const Schema& schema, const InputNode& table, std::string_view parent,
                 void* object, ReadScope& scope) {
  for (const InputMember& member : table.members) {
    const std::string path = Join(parent, member.key);
    if (const SchemaKey* key = schema.FindKey(path)) {
      ReadKey(*key, member, object, scope);
    } else if (const SchemaTable* sub = schema.FindTable(path)) {
      ReadTableMember(*sub, member, object, scope);
    } else if (schema.IsSection(path)) {
      if (!RequireTable(member, path, Concat({"a table [", TomlPath(scope.Path(path)), "]"}),
                        scope)) {
        continue;
      }
      scope.context().Record(scope.Path(path), {member.line, member.value.text});
      ReadMembers(schema, member.value, path, object, scope);
    } else {
      scope.IssueAt(member.line, path, member.value.text,
                    UnknownNameExpectation(schema, scope.prefix(), parent, member.key));
    }
  }
}

std::string MissingArrayExpectation(const SchemaTable& table, std::string_view prefix) {
  const std::string space = table.items_doc.empty() ? "" : " ";
  return Concat(
      {"one or more ", table.Header(prefix), " tables", space, table.items_doc, "; required"});
}

}  // namespace

void ReadTable(const Schema& schema, const InputNode& table, void* object, ReadScope& scope) {
  ReadMembers(schema, table, "", object, scope);
}

void FinishTable(const Schema& schema, void* object, ReadScope& scope) {
  for (const SchemaKey& key : schema.keys) {
    if (scope.Given(key.path) || !key.IsRequired(object)) continue;
    std::string expected = key.rule.Describe() + "; required";
    if (!key.required.when.empty()) expected += Concat({" ", key.required.when});
    const std::string_view section = key.Section();
    const int line = section.empty() ? scope.line() : scope.LineOf(section);
    scope.IssueAt(line, key.path, "", std::move(expected));
  }
  for (const SchemaTable& table : schema.tables) {
    if (table.kind != TableKind::kArray || table.size(object) >= table.min_items) continue;
    const Origin* origin = scope.Find(table.path);
    scope.IssueAt(scope.LineOf(table.path), table.path, origin ? origin->text : "",
                  MissingArrayExpectation(table, scope.prefix()));
  }
  if (schema.finish != nullptr) schema.finish(object, scope);
}

}  // namespace sixdof
