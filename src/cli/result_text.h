#pragma once
// Reading the text files of result folders (for `sixdof plot` and `sixdof export`): CSV records
// with quoted fields, and JSON strings of summary.json / statistics.json.

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof::cli {

/// The next CSV record of `in` into *fields; false at the end. A field may be quoted ("" is a
/// quote; commas and line breaks inside, as in samples.csv's message); CR is dropped outside
/// quotes. *line (if not null) counts the line breaks read.
bool NextCsvRecord(std::istream& in, std::vector<std::string>* fields, int* line = nullptr);

/// The JSON string whose text starts at text[at] (after the opening quote), escapes decoded;
/// std::nullopt when it does not end; a \u escape of the basic plane only (others as '?').
std::optional<std::string> JsonString(std::string_view text, std::size_t at);

/// The folder's own name ("dir/" is "dir").
std::string FolderName(const std::filesystem::path& dir);

/// The name a result folder's `file` gives as its `key` (`"key": "..."` in a JSON file that
/// sixdof wrote: summary.json's "problem", optimization.json's "optimization"), else the
/// folder's own name; the file is read within the input policy's size limit (InputError
/// naming it otherwise). Titles are gnuplot arguments, never script text.
std::string ResultName(const std::filesystem::path& dir, const std::string& file, const std::string& key);

}  // namespace sixdof::cli
