#include "cli/result_text.h"

#include <cstdlib>
#include <fstream>

#include "sixdof/input/input_file.h"

namespace sixdof::cli {
namespace {

/// A code point of the basic plane as UTF-8 ('?' for a surrogate or a larger value).
void AppendUtf8(unsigned long c, std::string* out) {
  if ((c >= 0xD800 && c <= 0xDFFF) || c > 0xFFFF) *out += '?';
  else if (c < 0x80) *out += static_cast<char>(c);
  else if (c < 0x800) *out += static_cast<char>(0xC0 | (c >> 6)), *out += static_cast<char>(0x80 | (c & 0x3F));
  else
    *out += static_cast<char>(0xE0 | (c >> 12)), *out += static_cast<char>(0x80 | ((c >> 6) & 0x3F)),
        *out += static_cast<char>(0x80 | (c & 0x3F));
}

}  // namespace

/// The next CSV record of `in` (quoted fields may hold commas and line breaks, "" a quote);
/// *line counts the line breaks read. False at the end.
bool NextCsvRecord(std::istream& in, std::vector<std::string>* fields, int* line) {
  std::streambuf* buf = in.rdbuf();
  fields->assign(1, "");
  bool quoted = false, any = false;
  for (int c; (c = buf->sbumpc()) != std::char_traits<char>::eof();) {
    any = true;
    if (c == '\n' && line != nullptr) ++*line;
    if (quoted && c == '"' && buf->sgetc() == '"') fields->back() += static_cast<char>(buf->sbumpc());
    else if (c == '"') quoted = !quoted;
    else if (!quoted && c == ',') fields->emplace_back();
    else if (!quoted && c == '\n') break;
    else if (quoted || c != '\r') fields->back() += static_cast<char>(c);
  }
  return any;
}

/// The JSON string whose text starts at text[at] (after the opening quote), escapes decoded;
/// std::nullopt when it does not end; a \u escape of the basic plane only (others as '?').
std::optional<std::string> JsonString(std::string_view text, std::size_t at) {
  std::string value;
  for (std::size_t i = at; i < text.size(); ++i) {
    if (text[i] == '"') return value;
    if (text[i] != '\\') {
      value += text[i];
      continue;
    }
    if (++i >= text.size()) return std::nullopt;
    switch (text[i]) {
      case 'n': value += '\n'; break;
      case 't': value += '\t'; break;
      case 'r': value += '\r'; break;
      case 'b': value += '\b'; break;
      case 'f': value += '\f'; break;
      case 'u': {
        if (i + 4 >= text.size()) return std::nullopt;
        const std::string hex(text.substr(i + 1, 4));
        char* end = nullptr;
        const unsigned long c = std::strtoul(hex.c_str(), &end, 16);
        AppendUtf8(end == hex.c_str() + 4 ? c : '?', &value);
        i += 4;
        break;
      }
      default: value += text[i];  // \" \\ \/
    }
  }
  return std::nullopt;
}

std::string FolderName(const std::filesystem::path& dir) {
  std::filesystem::path normal = std::filesystem::absolute(dir).lexically_normal();
  if (normal.filename().empty()) normal = normal.parent_path();
  return normal.filename().string();
}

std::string ResultName(const std::filesystem::path& dir, const std::string& file, const std::string& key) {
  const std::filesystem::path json = dir / file;
  if (!std::filesystem::exists(json)) return FolderName(dir);
  const std::string text = ReadInputFile(json, file + " written by sixdof");  // size-limited
  const std::string quoted = "\"" + key + "\": \"";
  const std::size_t at = text.find(quoted);
  const auto name = at == std::string::npos ? std::nullopt : JsonString(text, at + quoted.size());
  return name && !name->empty() ? *name : FolderName(dir);
}

}  // namespace sixdof::cli
