#pragma once
// Reading the text files of result folders (for `sixdof plot` and `sixdof export`): the
// top-level members of summary.json / statistics.json (nlohmann::json). Their CSV files are
// read with input/csv_columns.h (ReadCsvRecord, SplitCsvLine).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof::cli {

/// The top-level string and number members of a JSON object that sixdof wrote (read with
/// nlohmann::json within the input policy's size limit). InputError naming the file, with
/// `what`, when it is missing, too large, not a regular file or not a JSON object.
struct JsonMembers {
  std::map<std::string, std::string> strings;
  std::map<std::string, double> numbers;
};
JsonMembers ReadJsonMembers(const std::filesystem::path& file, const std::string& what);

/// The folder's own name ("dir/" is "dir").
std::string FolderName(const std::filesystem::path& dir);

/// The name a result folder's `file` gives as its `key` (`"key": "..."` in a JSON file that
/// sixdof wrote: summary.json's "problem", optimization.json's "optimization"), else the
/// folder's own name; the file is read within the input policy's size limit (InputError
/// naming it otherwise). Titles are gnuplot arguments, never script text.
std::string ResultName(const std::filesystem::path& dir, const std::string& file, const std::string& key);

}  // namespace sixdof::cli
