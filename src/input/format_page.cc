#include "sixdof/input/format_page.h"

#include <algorithm>

#include "sixdof/input/value.h"
#include "sixdof/input/value_text.h"

namespace sixdof {
namespace {

constexpr std::string_view kBegin = "<!-- keys: ";
constexpr std::string_view kBeginEnd = " -->\n";
constexpr std::string_view kEnd = "<!-- end keys -->";
constexpr std::string_view kHeader =
    "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";

std::string Cell(std::string_view text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|') cell += '\\';
    cell += c;
  }
  return cell;
}

std::string DefaultCell(const SchemaKey& key, const Schema& schema) {
  if (!key.default_doc.empty()) return std::string(key.default_doc);
  if (key.required.applies != nullptr) {
    return key.required.when.empty() ? "**required**" : Concat({"required ", key.required.when});
  }
  if (key.get == nullptr || schema.defaults == nullptr) return "";
  const std::string value = FormatValue(key.get(schema.defaults()), key.rule.kind);
  return value.empty() ? "not set" : Concat({"`", value, "`"});
}

/// "| a | b |  |" -> "| a | b | |": one markdown table row.
std::string Row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& cell : cells)
    row += cell.empty() ? " |" : Concat({" ", Cell(cell), " |"});
  return row + "\n";
}

std::string KeyRow(const SchemaKey& key, const Schema& schema) {
  const std::string type = key.rule.TypeName() + (key.optional ? ", optional" : "");
  return Row({Concat({"`", key.Name(), "`"}), type, DefaultCell(key, schema),
              std::string(key.rule.unit), std::string(key.doc)});
}

std::string OpenRow(const SchemaTable& table) {
  std::string meaning(table.doc);
  if (!table.names_doc.empty()) meaning += "; each name: " + std::string(table.names_doc);
  return Row({"*name*", table.value.TypeName(), "", std::string(table.value.unit), meaning});
}

/// Collects blocks: rows are appended to the block of that name (created on first use).
class BlockCollector {
 public:
  void Collect(const Schema& schema, const std::string& block_of_top, const std::string& prefix) {
    for (const SchemaKey& key : schema.keys) {
      const std::string_view section = key.Section();
      const std::string block = section.empty() ? block_of_top : prefix + std::string(section);
      if (!block.empty()) Add(block, std::string(key.Name()), KeyRow(key, schema));
    }
    for (const SchemaTable& table : schema.tables) {
      const std::string name =
          table.doc_name.empty() ? prefix + table.path : std::string(table.doc_name);
      if (table.kind == TableKind::kOpen) Add(name, "", OpenRow(table));
      if (table.kind == TableKind::kSection || table.kind == TableKind::kArray) {
        Collect(*table.schema, name, prefix + table.path + ".");
      }
    }
  }

  std::vector<FormatBlock> Blocks() const {
    std::vector<FormatBlock> blocks;
    for (const auto& [name, rows] : blocks_) {
      std::string markdown(kHeader);
      for (const auto& row : rows) markdown += row.second;
      blocks.push_back({name, markdown});
    }
    return blocks;
  }

 private:
  void Add(const std::string& block, const std::string& key, std::string row) {
    auto it = std::find_if(blocks_.begin(), blocks_.end(),
                           [&](const auto& b) { return b.first == block; });
    if (it == blocks_.end()) it = blocks_.insert(blocks_.end(), {block, {}});
    const bool known = !key.empty() && std::any_of(it->second.begin(), it->second.end(),
                                                   [&](const auto& r) { return r.first == key; });
    if (!known) it->second.emplace_back(key, std::move(row));
  }

  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> blocks_;
};

const FormatBlock* FindBlock(const std::vector<FormatBlock>& blocks, std::string_view name) {
  const auto it = std::find_if(blocks.begin(), blocks.end(),
                               [&](const FormatBlock& b) { return b.name == name; });
  return it == blocks.end() ? nullptr : &*it;
}

}  // namespace

std::vector<FormatBlock> FormatBlocks(const Schema& schema) {
  BlockCollector collector;
  collector.Collect(schema, "", "");
  return collector.Blocks();
}

std::string RegenerateFormatPage(std::string_view page, const Schema& schema,
                                 std::vector<std::string>* problems) {
  const std::vector<FormatBlock> blocks = FormatBlocks(schema);
  std::vector<std::string> seen;
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t begin = page.find(kBegin, at);
    const std::size_t name_end =
        begin == std::string_view::npos ? begin : page.find(kBeginEnd, begin);
    const std::size_t end =
        name_end == std::string_view::npos ? name_end : page.find(kEnd, name_end);
    if (end == std::string_view::npos) break;
    const std::string name(page.substr(begin + kBegin.size(), name_end - begin - kBegin.size()));
    out.append(page.substr(at, name_end + kBeginEnd.size() - at));
    if (const FormatBlock* block = FindBlock(blocks, name)) {
      out += block->markdown;
    } else {
      out.append(page.substr(name_end + kBeginEnd.size(), end - name_end - kBeginEnd.size()));
      problems->push_back("the block \"" + name + "\" names no table of keys of the registry");
    }
    seen.push_back(name);
    at = end;
  }
  out.append(page.substr(at));
  for (const FormatBlock& block : blocks) {
    if (std::find(seen.begin(), seen.end(), block.name) != seen.end()) continue;
    problems->push_back("no block for the keys of [" + block.name + "]");
    out += "\n## [" + block.name + "]\n\n" + std::string(kBegin) + block.name +
           std::string(kBeginEnd) + block.markdown + std::string(kEnd) + "\n";
  }
  return out;
}

}  // namespace sixdof
