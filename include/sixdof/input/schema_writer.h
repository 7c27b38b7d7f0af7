#pragma once
// Resolved copies: the TOML text of a spec struct through its schema, every key with its
// value after defaults and overrides (optional keys only when set), so that reading the text
// again gives the same spec; and the comparison that proves it (DifferingPaths).

#include <string>
#include <string_view>
#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

/// The keys and tables of `object`: keys at the top of the schema first (no header), then
/// each section "\n[<prefix><section>]\n" with one "key = value  # doc [unit]" line per key,
/// then the tables in schema order (sections by their `write` hook or keys, open tables one
/// "name = value" line per entry, arrays one "[[...]]" block per item, subtrees by their
/// hook). `prefix` ("base.") goes before every header.
std::string FormatSchemaTables(const Schema& schema, const void* object,
                               std::string_view prefix = "");

/// "key = value  # doc [unit]\n" (a bare or quoted key).
std::string FormatKeyLine(std::string_view name, const std::string& value, std::string_view doc,
                          std::string_view unit);

/// TOML key text: bare when it can be, else quoted.
std::string FormatTomlKey(std::string_view name);

/// Display paths of every key, item and table entry whose values differ between two objects
/// of the schema (doubles bit for bit, NaNs equal); empty when the file cannot tell them
/// apart.
std::vector<std::string> DifferingPaths(const Schema& schema, const void* a, const void* b,
                                        std::string_view prefix = "");

}  // namespace sixdof
