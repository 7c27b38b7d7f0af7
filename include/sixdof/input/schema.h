#pragma once
// The registry of one input-file kind: every key (dotted path, value rule, unit, default,
// one-line doc, requirement, accessor into the spec struct) and every table (sub-table
// sections, arrays of tables with their own item schema, open tables of user-chosen names,
// and subtrees read by another schema). The generic reader (input/schema_reader.h), the
// resolved-copy writer (input/schema_writer.h) and the FORMAT pages (input/format_page.h)
// all work from it; a file kind is a Schema plus its cross-field checks.
//
// Accessors take the spec struct as void*: a schema is built for one struct type (the
// typed builders of input/schema_builders.h generate the accessors from member pointers).

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sixdof/input/document.h"
#include "sixdof/input/value.h"

namespace sixdof {

class ReadScope;
struct Schema;
struct SchemaTable;

/// When a key must be given (in the file or with --set) rather than left at its default.
struct Requirement {
  bool (*applies)(const void* object) = nullptr;  ///< nullptr: never required
  std::string_view when;                          ///< condition for messages; "" = always
};

/// One key.
struct SchemaKey {
  std::string path;  ///< dotted, relative to its schema: "vehicle.mass_kg", "lower"
  ValueRule rule;
  bool optional = false;  ///< may be not set (get gives std::monostate): written only when set
  std::string_view doc;   ///< one line
  Requirement required;
  std::string_view default_doc;  ///< FORMAT page's default column, when not the default value
  /// The current value; nullptr: an input-only key, never written back (e.g. a file name
  /// whose content the resolved copy holds inline).
  InputValue (*get)(const void* object) = nullptr;
  /// Stores a value of rule.kind; "" on success, else what was expected.
  std::string (*set)(void* object, const InputValue& value) = nullptr;

  // Modifiers for registry tables: Key<...>(...).Allow({"a", "b"}).Require(kRequired).
  SchemaKey Allow(std::vector<std::string_view> values) && {
    rule.allowed = std::move(values);
    return std::move(*this);
  }
  SchemaKey Check(std::vector<ValueCheck> checks) && {
    rule.checks = std::move(checks);
    return std::move(*this);
  }
  SchemaKey Require(Requirement requirement) && {
    required = requirement;
    return std::move(*this);
  }
  SchemaKey DefaultDoc(std::string_view text) && {
    default_doc = text;
    return std::move(*this);
  }
  SchemaKey InputOnly() && {  ///< read, never written back (get = nullptr)
    get = nullptr;
    return std::move(*this);
  }
  SchemaKey Describe(std::string_view description) && {  ///< "a metric name" for messages
    rule.description = description;
    return std::move(*this);
  }
  SchemaKey Kind(ValueKind kind) && {  ///< another shape for the member (kNumberGrid, ...)
    rule.kind = kind;
    return std::move(*this);
  }

  std::string_view Section() const;  ///< "vehicle" for "vehicle.mass_kg"; "" for "lower"
  std::string_view Name() const;     ///< "mass_kg"
  bool IsNumericScalar() const;      ///< a number or an integer (not a list)
  bool IsRequired(const void* object) const;
};

enum class TableKind {
  kSection,  ///< [path]: the keys of `schema`, read into the object `open` gives
  kArray,    ///< [[path]]: an array of tables, each read by `schema` into a new element
  kOpen,     ///< [path]: names chosen by the user, each with a value of `value`
  kSubtree,  ///< [path.*]: a whole document of another kind, read by `read`
};

/// One table of a file kind. Fields are grouped by the kind that uses them.
struct SchemaTable {
  std::string path;  ///< relative to its schema: "aero.cx", "variables", "solver.options"
  TableKind kind = TableKind::kSection;
  std::string_view doc;       ///< one line
  std::string_view doc_name;  ///< its FORMAT block; "" = path (tables sharing keys share one)
  const Schema* schema =
      nullptr;  ///< kSection, kArray: keys of one table; kSubtree: the other kind's

  // kSection: where its keys go and come from.
  void* (*open)(void* object, const SchemaTable& table, ReadScope& scope) = nullptr;
  void (*close)(void* object, const SchemaTable& table, ReadScope& scope) = nullptr;  ///< optional
  /// kSection, kSubtree: the object to write from and compare, nullptr when absent; or (a
  /// section) `write` for a custom text.
  const void* (*view)(const void* object, const SchemaTable& table) = nullptr;
  std::string (*write)(const void* object, const SchemaTable& table,
                       std::string_view prefix) = nullptr;
  /// Round-trip comparison of a custom section (with `write`); nullptr: by its keys.
  bool (*same)(const void* a, const void* b, const SchemaTable& table) = nullptr;

  // kArray
  bool single_table = false;  ///< a single [path] table is also accepted (item "path.")
  std::size_t min_items = 0;
  std::string_view items_doc;  ///< "with path, lower, upper", for the missing-table message
  void* (*append)(void* object) = nullptr;
  std::size_t (*size)(const void* object) = nullptr;
  const void* (*item)(const void* object, std::size_t index) = nullptr;

  // kOpen
  ValueRule value;                                     ///< every entry's value
  std::vector<std::string_view> (*names)() = nullptr;  ///< accepted names; nullptr: any
  std::string_view names_doc;  ///< what a name is ("an observable (a trajectory.csv column)")
  std::string (*set_entry)(void* object, const std::string& name, const InputValue& value,
                           int line) = nullptr;
  std::vector<std::pair<std::string, InputValue>> (*entries)(const void* object) = nullptr;

  // kSubtree: `read` gets the subtree's table (to read it with `schema`, now or later);
  // it is written and compared through `schema` and `view`.
  void (*read)(void* object, const InputNode& node, ReadScope& scope) = nullptr;

  /// "[path]" or "[[path]]", with a prefix ("base."; item indices "[2]" in it are dropped:
  /// the header as TOML writes it).
  std::string Header(std::string_view prefix = "") const;

  // Modifiers for registry tables: ArrayOf<...>(...).AtLeastOne("with a path").
  SchemaTable AtLeastOne(std::string_view what_items_have) && {  ///< kArray: min_items = 1
    min_items = 1;
    items_doc = what_items_have;
    return std::move(*this);
  }
  SchemaTable OrSingleTable() && {  ///< kArray: a single [path] table is also accepted
    single_table = true;
    return std::move(*this);
  }
};

/// A display path as a TOML path: "dispersion[2].point" -> "dispersion.point".
std::string TomlPath(std::string_view display_path);

/// A name directly under a path of a schema: a key, a section or a table.
struct SchemaChild {
  std::string_view name;               ///< "mass_kg", "vehicle", "cx"
  const SchemaKey* key = nullptr;      ///< when a key
  const SchemaTable* table = nullptr;  ///< when a table
};

/// The keys and tables of one file kind, or of one table of it (an array item).
struct Schema {
  std::string_view name;        ///< "problem", "optimization", "[[variables]] table", for messages
  std::vector<SchemaKey> keys;  ///< sections in order, keys in member order
  std::vector<SchemaTable> tables;  ///< after the keys in the resolved copy
  /// Cross-field checks and derived defaults after the keys of one table are read (array
  /// items: each item; documents: the loader calls FinishTable).
  void (*finish)(void* object, ReadScope& scope) = nullptr;
  /// A default-constructed object: the FORMAT pages' defaults.
  const void* (*defaults)() = nullptr;

  const SchemaKey* FindKey(std::string_view path) const;
  const SchemaTable* FindTable(std::string_view path) const;
  /// Whether `path` is a section: a proper prefix of some key's or table's path.
  bool IsSection(std::string_view path) const;
  /// The top-level sections ("problem", "earth", ...) in order of first appearance.
  std::vector<std::string_view> Sections() const;
  /// Key names of one section ("" = keys at the top), in order.
  std::vector<std::string_view> KeyNames(std::string_view section) const;
  /// What may appear directly under `path` ("" = the top), in order.
  std::vector<SchemaChild> Children(std::string_view path) const;
};

}  // namespace sixdof
