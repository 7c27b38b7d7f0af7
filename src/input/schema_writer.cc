#include "sixdof/input/schema_writer.h"

#include <algorithm>

#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

std::string KeyLines(const Schema& schema, const void* object, std::string_view section) {
  std::string text;
  for (const SchemaKey& key : schema.keys) {
    if (key.Section() != section || key.get == nullptr) continue;
    const std::string value = FormatValue(key.get(object), key.rule.kind);
    if (!value.empty()) text += FormatKeyLine(key.Name(), value, key.doc, key.rule.unit);
  }
  return text;
}

/// Sections in order of first appearance (keys at the top excluded).
std::vector<std::string_view> KeySections(const Schema& schema) {
  std::vector<std::string_view> sections;
  for (const SchemaKey& key : schema.keys) {
    const std::string_view section = key.Section();
    if (!section.empty() &&
        std::find(sections.begin(), sections.end(), section) == sections.end()) {
      sections.push_back(section);
    }
  }
  return sections;
}

std::string OpenTableText(const SchemaTable& table, const void* object, std::string_view prefix) {
  const auto entries = table.entries(object);
  if (entries.empty()) return "";
  std::string text = Concat({"\n", table.Header(prefix), "\n"});
  for (const auto& [name, value] : entries) {
    text += FormatTomlKey(name) + " = " + FormatValue(value, table.value.kind) + "\n";
  }
  return text;
}

std::string TableText(const SchemaTable& table, const void* object, std::string_view prefix) {
  const std::string inner = std::string(prefix) + table.path + ".";
  switch (table.kind) {
    case TableKind::kSection: {
      if (table.write != nullptr) return table.write(object, table, prefix);
      const void* section = table.view(object, table);
      if (section == nullptr) return "";
      return Concat(
          {"\n", table.Header(prefix), "\n", FormatSchemaTables(*table.schema, section, inner)});
    }
    case TableKind::kArray: {
      std::string text;
      for (std::size_t i = 0; i < table.size(object); ++i) {
        text += Concat({"\n", table.Header(prefix), "\n",
                        FormatSchemaTables(*table.schema, table.item(object, i), inner)});
      }
      return text;
    }
    case TableKind::kOpen:
      return OpenTableText(table, object, prefix);
    case TableKind::kSubtree:
      return FormatSchemaTables(*table.schema, table.view(object, table), inner);
  }
  return "";
}

void Differ(const std::string& path, bool differ, std::vector<std::string>& out) {
  if (differ) out.push_back(path);
}

void DifferingTable(const SchemaTable& table, const void* a, const void* b, const std::string& path,
                    std::vector<std::string>& out) {
  const std::string inner = path + ".";
  switch (table.kind) {
    case TableKind::kSubtree:
    case TableKind::kSection:
      if (table.same != nullptr) return Differ(path, !table.same(a, b, table), out);
      if (table.view(a, table) == nullptr || table.view(b, table) == nullptr) {
        return Differ(path, table.view(a, table) != table.view(b, table), out);
      }
      for (std::string& p :
           DifferingPaths(*table.schema, table.view(a, table), table.view(b, table), inner)) {
        out.push_back(std::move(p));
      }
      return;
    case TableKind::kArray:
      if (table.size(a) != table.size(b)) return out.push_back(path);
      for (std::size_t i = 0; i < table.size(a); ++i) {
        for (std::string& p : DifferingPaths(*table.schema, table.item(a, i), table.item(b, i),
                                             path + "[" + std::to_string(i + 1) + "].")) {
          out.push_back(std::move(p));
        }
      }
      return;
    case TableKind::kOpen: {
      const auto x = table.entries(a);
      const auto y = table.entries(b);
      const bool same =
          std::equal(x.begin(), x.end(), y.begin(), y.end(), [](const auto& p, const auto& q) {
            return p.first == q.first && SameValue(p.second, q.second);
          });
      return Differ(path, !same, out);
    }
  }
}

}  // namespace

std::string FormatTomlKey(std::string_view name) {
  const bool bare = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  return bare ? std::string(name) : QuoteTomlString(name);
}

std::string FormatKeyLine(std::string_view name, const std::string& value, std::string_view doc,
                          std::string_view unit) {
  std::string line = FormatTomlKey(name) + " = " + value;
  if (!doc.empty()) line += "  # " + std::string(doc);
  if (!unit.empty()) line += " [" + std::string(unit) + "]";
  return line + "\n";
}

std::string FormatSchemaTables(const Schema& schema, const void* object, std::string_view prefix) {
  std::string text = KeyLines(schema, object, "");
  for (const std::string_view section : KeySections(schema)) {
    // A section whose keys are all optional and unset ([launcher] of a problem without
    // one) is left out.
    const std::string lines = KeyLines(schema, object, section);
    if (lines.empty()) continue;
    text += "\n[" + std::string(prefix) + std::string(section) + "]\n" + lines;
  }
  for (const SchemaTable& table : schema.tables) text += TableText(table, object, prefix);
  return text;
}

std::vector<std::string> DifferingPaths(const Schema& schema, const void* a, const void* b,
                                        std::string_view prefix) {
  std::vector<std::string> out;
  for (const SchemaKey& key : schema.keys) {
    if (key.get == nullptr) continue;
    Differ(std::string(prefix) + key.path, !SameValue(key.get(a), key.get(b)), out);
  }
  for (const SchemaTable& table : schema.tables) {
    DifferingTable(table, a, b, std::string(prefix) + table.path, out);
  }
  return out;
}

}  // namespace sixdof
