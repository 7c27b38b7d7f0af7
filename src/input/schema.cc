#include "sixdof/input/schema.h"

#include <algorithm>
#include <optional>

namespace sixdof {
namespace {

/// The component of `path` right under `parent` ("" = the top), and whether more follows;
/// std::nullopt when `path` is not below `parent`.
std::optional<std::pair<std::string_view, bool>> ComponentUnder(std::string_view path,
                                                                std::string_view parent) {
  if (!parent.empty()) {
    if (path.size() <= parent.size() + 1 || !path.starts_with(parent) ||
        path[parent.size()] != '.') {
      return std::nullopt;
    }
    path.remove_prefix(parent.size() + 1);
  }
  const auto dot = path.find('.');
  if (dot == std::string_view::npos) return std::make_pair(path, false);
  return std::make_pair(path.substr(0, dot), true);
}

void AddChild(std::vector<SchemaChild>& children, SchemaChild child) {
  const auto same = [&](const SchemaChild& c) { return c.name == child.name; };
  const auto it = std::find_if(children.begin(), children.end(), same);
  if (it == children.end()) {
    children.push_back(child);
  } else if (it->key == nullptr && it->table == nullptr) {
    it->key = child.key;  // a section that is also a key or table: keep the more precise one
    it->table = child.table;
  }
}

}  // namespace

std::string_view SchemaKey::Section() const {
  const auto dot = std::string_view(path).rfind('.');
  return dot == std::string_view::npos ? std::string_view() : std::string_view(path).substr(0, dot);
}

std::string_view SchemaKey::Name() const {
  const auto dot = std::string_view(path).rfind('.');
  return dot == std::string_view::npos ? std::string_view(path)
                                       : std::string_view(path).substr(dot + 1);
}

bool SchemaKey::IsNumericScalar() const {
  return rule.kind == ValueKind::kNumber || rule.kind == ValueKind::kInteger;
}

bool SchemaKey::IsRequired(const void* object) const {
  return required.applies != nullptr && required.applies(object);
}

std::string TomlPath(std::string_view display_path) {
  std::string path;
  bool in_index = false;
  for (const char c : display_path) {
    if (c == '[') in_index = true;
    if (!in_index) path += c;
    if (c == ']') in_index = false;
  }
  return path;
}

std::string SchemaTable::Header(std::string_view prefix) const {
  const std::string name = TomlPath(prefix) + path;
  return kind == TableKind::kArray ? "[[" + name + "]]" : "[" + name + "]";
}

const SchemaKey* Schema::FindKey(std::string_view path) const {
  const auto it = std::find_if(keys.begin(), keys.end(),
                               [&](const SchemaKey& key) { return key.path == path; });
  return it == keys.end() ? nullptr : &*it;
}

const SchemaTable* Schema::FindTable(std::string_view path) const {
  const auto it = std::find_if(tables.begin(), tables.end(),
                               [&](const SchemaTable& table) { return table.path == path; });
  return it == tables.end() ? nullptr : &*it;
}

bool Schema::IsSection(std::string_view path) const {
  const auto below = [&](std::string_view candidate) {
    return candidate.size() > path.size() && candidate.starts_with(path) &&
           candidate[path.size()] == '.';
  };
  return std::any_of(keys.begin(), keys.end(), [&](const SchemaKey& k) { return below(k.path); }) ||
         std::any_of(tables.begin(), tables.end(),
                     [&](const SchemaTable& t) { return below(t.path); });
}

std::vector<std::string_view> Schema::Sections() const {
  std::vector<std::string_view> sections;
  for (const SchemaChild& child : Children("")) {
    if (child.key == nullptr && child.table == nullptr) sections.push_back(child.name);
  }
  return sections;
}

std::vector<std::string_view> Schema::KeyNames(std::string_view section) const {
  std::vector<std::string_view> names;
  for (const SchemaKey& key : keys) {
    if (key.Section() == section) names.push_back(key.Name());
  }
  return names;
}

std::vector<SchemaChild> Schema::Children(std::string_view path) const {
  std::vector<SchemaChild> children;
  for (const SchemaKey& key : keys) {
    if (const auto component = ComponentUnder(key.path, path)) {
      AddChild(children, {component->first, component->second ? nullptr : &key, nullptr});
    }
  }
  for (const SchemaTable& table : tables) {
    if (const auto component = ComponentUnder(table.path, path)) {
      AddChild(children, {component->first, nullptr, component->second ? nullptr : &table});
    }
  }
  return children;
}

}  // namespace sixdof
