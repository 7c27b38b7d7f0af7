#pragma once
// A parsed input file as a plain tree, independent of the TOML library: tables (members in
// key order), arrays, strings, integers, floats, booleans and dates/times, each node with its
// source line and column and the text of the value as the user wrote it (for messages).
//
// ParseInputDocument is the only door to the TOML parser (src/input/toml_document.cc is the
// one translation unit that includes toml++); every reader of an input file (problem,
// optimization, fit, ...) walks this tree through a schema (input/schema.h).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/core/error.h"

namespace sixdof {

/// What a node holds.
enum class NodeKind { kTable, kArray, kString, kInteger, kFloat, kBoolean, kDateTime };

struct InputMember;

/// One value of a parsed document.
struct InputNode {
  NodeKind kind = NodeKind::kTable;
  int line = 0;    ///< 1-based line where the value (a table: its header) starts; 0: unknown
  int column = 0;  ///< 1-based column, in code points
  /// The value as written when it lies on one line ("1.5e3", "\"wgs84\"", "[0, 1]"), else a
  /// rendering of it on one line; a table from a header is "[a.b]", an array-of-tables
  /// element "[[a]]". Never empty.
  std::string text;
  std::string string_value;          ///< kString; kDateTime: as written
  std::int64_t integer_value = 0;    ///< kInteger
  double float_value = 0.0;          ///< kFloat
  bool bool_value = false;           ///< kBoolean
  std::vector<InputNode> items;      ///< kArray
  std::vector<InputMember> members;  ///< kTable, in key order
  bool from_header = false;  ///< kTable: a [header] or [[header]] table (not an inline {...})

  bool IsTable() const { return kind == NodeKind::kTable; }
  bool IsArray() const { return kind == NodeKind::kArray; }
  bool IsNumber() const { return kind == NodeKind::kInteger || kind == NodeKind::kFloat; }
  /// kFloat or kInteger as a double.
  double Number() const;
  /// An array whose every element is a table (TOML's [[array of tables]] or inline ones).
  bool IsArrayOfTables() const;
  /// The member `key` of a table; nullptr if absent or not a table.
  const InputNode* Find(std::string_view key) const;
};

/// One key of a table and its value.
struct InputMember {
  std::string key;
  int line = 0;  ///< of the key
  int column = 0;
  InputNode value;
};

/// A parsed document: the root table, or the one syntax issue that stopped the parser.
struct InputDocument {
  InputNode root;
  std::optional<InputIssue> syntax_issue;  ///< file, line, the line's text, "valid TOML: ..."
};

/// Parses TOML text. A UTF-8 byte-order mark at the start is skipped. `source_name` names the
/// file in the syntax issue.
InputDocument ParseInputDocument(std::string_view text, const std::string& source_name);

/// One TOML value on its own ("1.5", "true", "\"text\"", "[0, 1e3]"), as `--set` gives it:
/// std::nullopt when the text is not exactly one valid TOML value on one line.
std::optional<InputNode> ParseInputValue(std::string_view text);

}  // namespace sixdof
