#include "cli/result_text.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "sixdof/core/error.h"
#include "sixdof/input/input_file.h"

namespace sixdof::cli {

std::string FolderName(const std::filesystem::path& dir) {
  std::filesystem::path normal = std::filesystem::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

JsonMembers ReadJsonMembers(const std::filesystem::path& file, const std::string& what) {
  const std::string text = ReadInputFile(file, what);  // within the input policy's size limit
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {  // the line, never the text (not an input)
    const std::size_t at = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    throw InputError(InputIssue{file.string(), "", line, "", what + " (valid JSON; it is not, at this line)"});
  }
  if (!json.is_object())
    throw InputError(InputIssue{file.string(), "", 0, "", what + " (a JSON object)"});
  JsonMembers members;
  for (const auto& [key, value] : json.items()) {
    if (value.is_string()) members.strings[key] = value.get<std::string>();
    else if (value.is_number()) members.numbers[key] = value.get<double>();
  }
  return members;
}

std::string ResultName(const std::filesystem::path& dir, const std::string& file, const std::string& key) {
  const std::filesystem::path json = dir / file;
  if (!std::filesystem::exists(json)) return FolderName(dir);
  const JsonMembers members = ReadJsonMembers(json, file + " written by sixdof");
  const auto name = members.strings.find(key);
  return name != members.strings.end() && !name->second.empty() ? name->second : FolderName(dir);
}

}  // namespace sixdof::cli
