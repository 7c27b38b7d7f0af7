// The one translation unit that includes toml++: TOML text -> InputNode tree.

#include <toml++/toml.h>

#include <algorithm>
#include <string>
#include <utility>

#include "sixdof/input/document.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

/// The source text split into lines, to quote values as the user wrote them.
class SourceLines {
 public:
  explicit SourceLines(std::string_view text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      std::string_view line = text.substr(start, end - start);
      if (line.ends_with('\r')) line.remove_suffix(1);
      lines_.push_back(line);
      start = end + 1;
    }
  }

  /// The 1-based line, trimmed; "" when out of range.
  std::string_view Line(std::size_t line) const {
    return line >= 1 && line <= lines_.size() ? TrimBlanks(lines_[line - 1]) : std::string_view();
  }

  /// The text of a region that lies on one line; "" otherwise.
  std::string_view Excerpt(const toml::source_region& region) const {
    if (region.begin.line != region.end.line || region.begin.line < 1 ||
        region.begin.line > lines_.size()) {
      return {};
    }
    const std::string_view line = lines_[region.begin.line - 1];
    const std::size_t first = ByteOffset(line, region.begin.column);
    const std::size_t last = ByteOffset(line, region.end.column);
    return first < last ? line.substr(first, last - first) : std::string_view();
  }

 private:
  /// Byte offset of a 1-based column counted in UTF-8 code points, clamped to the line.
  static std::size_t ByteOffset(std::string_view line, std::size_t column) {
    std::size_t code_points = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const bool lead_byte = (static_cast<unsigned char>(line[i]) & 0xC0) != 0x80;
      if (lead_byte && ++code_points == column) return i;
    }
    return line.size();
  }

  std::vector<std::string_view> lines_;
};

/// TOML-like text of a parsed node on one line, for values that span lines.
std::string Render(const InputNode& node) {
  switch (node.kind) {
    case NodeKind::kString:
      return QuoteTomlString(node.string_value);
    case NodeKind::kInteger:
      return std::to_string(node.integer_value);
    case NodeKind::kFloat:
      return FormatDouble(node.float_value);
    case NodeKind::kBoolean:
      return node.bool_value ? "true" : "false";
    case NodeKind::kDateTime:
      return "(a date or time)";
    case NodeKind::kArray: {
      std::string text = "[";
      for (std::size_t i = 0; i < node.items.size(); ++i) {
        text += (i > 0 ? ", " : "") + node.items[i].text;
      }
      return text + "]";
    }
    case NodeKind::kTable:
      break;
  }
  std::string text = "{";
  for (const InputMember& member : node.members) {
    text += (text.size() > 1 ? ", " : " ") + member.key + " = " + member.value.text;
  }
  return text + " }";
}

/// Converts toml++ nodes, remembering the dotted path for the text of header tables.
class Converter {
 public:
  explicit Converter(const SourceLines& lines) : lines_(lines) {}

  InputNode Convert(const toml::node& node, const std::string& path, bool array_element) const {
    InputNode out;
    out.line = static_cast<int>(node.source().begin.line);
    out.column = static_cast<int>(node.source().begin.column);
    if (const auto* table = node.as_table()) {
      for (auto&& [key, value] : *table) out.members.push_back(Member(key, value, path));
      out.from_header = !table->is_inline();
      out.text = out.from_header ? (array_element ? "[[" + path + "]]" : "[" + path + "]") : "";
    } else if (const auto* array = node.as_array()) {
      out.kind = NodeKind::kArray;
      for (const toml::node& element : *array) out.items.push_back(Convert(element, path, true));
      const bool of_headers =
          !out.items.empty() && std::all_of(out.items.begin(), out.items.end(),
                                            [](const InputNode& item) { return item.from_header; });
      if (of_headers) out.text = "[[" + path + "]]";
    } else {
      Scalar(node, out);
    }
    if (out.text.empty()) {
      const std::string_view excerpt = lines_.Excerpt(node.source());
      out.text = excerpt.empty() ? Render(out) : std::string(excerpt);
    }
    if (out.kind == NodeKind::kDateTime) out.string_value = out.text;
    return out;
  }

 private:
  InputMember Member(const toml::key& key, const toml::node& value, const std::string& path) const {
    InputMember member;
    member.key = std::string(key.str());
    member.line = static_cast<int>(key.source().begin.line);
    member.column = static_cast<int>(key.source().begin.column);
    member.value = Convert(value, path.empty() ? member.key : path + "." + member.key, false);
    return member;
  }

  static void Scalar(const toml::node& node, InputNode& out) {
    if (const auto* s = node.as_string()) {
      out.kind = NodeKind::kString;
      out.string_value = s->get();
    } else if (const auto* i = node.as_integer()) {
      out.kind = NodeKind::kInteger;
      out.integer_value = i->get();
    } else if (const auto* f = node.as_floating_point()) {
      out.kind = NodeKind::kFloat;
      out.float_value = f->get();
    } else if (const auto* b = node.as_boolean()) {
      out.kind = NodeKind::kBoolean;
      out.bool_value = b->get();
    } else {
      out.kind = NodeKind::kDateTime;  // its text is the excerpt as written
    }
  }

  const SourceLines& lines_;
};

std::string_view WithoutByteOrderMark(std::string_view text) {
  return text.starts_with(kByteOrderMark) ? text.substr(kByteOrderMark.size()) : text;
}

}  // namespace

InputDocument ParseInputDocument(std::string_view raw_text, const std::string& source_name) {
  const std::string_view text = WithoutByteOrderMark(raw_text);
  const SourceLines lines(text);
  InputDocument document;
  document.root.line = 1;
  document.root.column = 1;
  document.root.text = "(the file)";
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    document.syntax_issue = InputIssue{source_name, "", static_cast<int>(begin.line),
                                       std::string(lines.Line(begin.line)),
                                       "valid TOML: " + std::string(error.description()) +
                                           " (column " + std::to_string(begin.column) + ")"};
    return document;
  }
  const InputNode converted = Converter(lines).Convert(root, "", false);
  document.root.members = converted.members;
  document.root.from_header = true;
  return document;
}

std::optional<InputNode> ParseInputValue(std::string_view text) {
  if (text.find_first_of("\r\n") != std::string_view::npos) return std::nullopt;
  const std::string document = "v = " + std::string(text);
  const InputDocument parsed = ParseInputDocument(document, "--set");
  if (parsed.syntax_issue || parsed.root.members.size() != 1) return std::nullopt;
  InputNode value = parsed.root.members.front().value;
  if (value.IsTable()) return std::nullopt;
  return value;
}

}  // namespace sixdof
