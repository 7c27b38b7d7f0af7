#include "sixdof/core/error.h"

#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>

namespace sixdof {
namespace {

/// Text longer than this is shown by its first kShownBytes and its length.
constexpr std::size_t kLongText = 240;
constexpr std::size_t kShownBytes = 160;

/// User text made safe for a one-line message: control characters (a NUL would cut the
/// message short, a line break would split it) as escapes (\n, \r, \u0000); tabs and UTF-8
/// text stay. A long text (a fuzzed 8 kB header cell) is cut at a character boundary after
/// kShownBytes, its length said.
std::string Printable(const std::string& text) {
  std::string_view shown = text;
  if (text.size() > kLongText) {
    std::size_t cut = kShownBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    shown = shown.substr(0, cut);
  }
  std::string out;
  for (const char c : shown) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04X", byte);
      out += escape;
    } else {
      out += c;
    }
  }
  if (shown.size() < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string JoinIssues(const std::vector<InputIssue>& issues) {
  std::string text;
  for (std::size_t i = 0; i < issues.size(); ++i) {
    if (i > 0) text += '\n';
    text += issues[i].Format();
  }
  return text;
}

}  // namespace

std::string InputIssue::Format() const {
  std::ostringstream out;
  if (!file.empty()) {
    out << Printable(file);
    if (line > 0) out << ':' << line;
    out << ": ";
  }
  if (!key_path.empty()) {
    out << Printable(key_path);
    out << (value.empty() ? " (missing)" : " = " + Printable(value));
    out << ": ";
  } else if (!value.empty()) {
    out << "'" << Printable(value) << "': ";
  }
  out << "expected " << expected;
  return out.str();
}

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(JoinIssues(issues)), issues_(std::move(issues)) {}

}  // namespace sixdof
