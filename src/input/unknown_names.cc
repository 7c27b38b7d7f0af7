// Unknown names: what was allowed there, and the likely intended name.

#include <algorithm>
#include <optional>
#include <string>

#include "sixdof/input/nearest_name.h"
#include "sixdof/input/schema_reader.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

std::string Join(std::string_view parent, std::string_view name) {
  return parent.empty() ? std::string(name) : std::string(parent) + "." + std::string(name);
}

/// How a child is shown: a key by its name, a section or table by its header.
std::string Display(const SchemaChild& child, std::string_view prefix, std::string_view parent,
                    bool in_list) {
  if (child.key != nullptr) {
    return in_list ? std::string(child.name) : std::string(prefix) + Join(parent, child.name);
  }
  if (child.table != nullptr) return child.table->Header(prefix);
  return Concat({"[", TomlPath(prefix), Join(parent, child.name), "]"});
}

/// A key anywhere in the schema named `name` ("gm_m3ps2" -> "earth.gm_m3ps2").
std::optional<std::string> PathWithName(const Schema& schema, std::string_view name) {
  for (const SchemaKey& key : schema.keys) {
    if (key.Name() == name) return key.path;
  }
  return std::nullopt;
}

std::string ListOf(const std::vector<SchemaChild>& children, std::string_view prefix,
                   std::string_view parent) {
  bool all_tables = !children.empty();
  for (const SchemaChild& child : children) all_tables &= child.key == nullptr;
  std::string text = all_tables ? "a section: one of " : "one of: ";
  for (std::size_t i = 0; i < children.size(); ++i) {
    text += (i > 0 ? ", " : "") + Display(children[i], prefix, parent, true);
  }
  return text;
}

}  // namespace

std::string UnknownNameExpectation(const Schema& schema, std::string_view prefix,
                                   std::string_view parent, std::string_view name,
                                   std::string_view rest) {
  const std::vector<SchemaChild> children = schema.Children(parent);
  std::vector<std::string_view> names;
  for (const SchemaChild& child : children) names.push_back(child.name);
  std::string expected = ListOf(children, prefix, parent);
  std::optional<std::string> suggestion;
  if (const auto near = NearestName(name, names)) {
    const SchemaChild& child = children[static_cast<std::size_t>(
        std::find(names.begin(), names.end(), *near) - names.begin())];
    const std::string full = Join(parent, *near);
    if (!rest.empty() && child.key == nullptr && schema.FindKey(full + "." + std::string(rest))) {
      suggestion = std::string(prefix) + full + "." + std::string(rest);
    } else {
      suggestion = Display(child, prefix, parent, false);
    }
  } else {
    const std::string_view last = rest.empty() ? name : rest.substr(rest.rfind('.') + 1);
    if (const auto path = PathWithName(schema, last)) suggestion = std::string(prefix) + *path;
  }
  if (suggestion) expected += "; did you mean " + *suggestion + "?";
  return expected;
}

std::string UnknownSetPathExpectation(const Schema& schema, std::string_view path) {
  // Descend through the sections the path names; the first component that is none is unknown.
  std::string parent;
  std::string_view remaining = path;
  while (true) {
    const auto dot = remaining.find('.');
    const std::string_view name = remaining.substr(0, dot);
    const std::string_view rest =
        dot == std::string_view::npos ? std::string_view() : remaining.substr(dot + 1);
    const std::string full = Join(parent, name);
    if (const SchemaTable* table = schema.FindTable(full);
        table != nullptr && table->schema != nullptr && !rest.empty()) {
      if (table->schema->FindKey(rest) != nullptr) {  // a known key that --set cannot reach
        return "a key --set reaches: " + std::string(rest) + " is a key of the [" + full +
               "] table, which is read as a whole from the problem file (edit it there)";
      }
      const auto last = rest.rfind('.');
      const std::string inner_parent =
          last == std::string_view::npos ? "" : std::string(rest.substr(0, last));
      return UnknownNameExpectation(*table->schema, full + ".", inner_parent,
                                    rest.substr(last == std::string_view::npos ? 0 : last + 1));
    }
    if (rest.empty() || !schema.IsSection(full)) {
      return UnknownNameExpectation(schema, "", parent, name, rest);
    }
    parent = full;
    remaining = rest;
  }
}

}  // namespace sixdof
