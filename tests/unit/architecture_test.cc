// The structure README's Design section states, checked against the code:
//  - the layer line ("core -> math -> ..."): a folder of src/ and include/sixdof/ includes only
//    from folders to its left (and itself);
//  - no file in src/ or include/ over 400 lines, except the key registries (data tables);
//  - no function over 80 lines (a function: a definition starting in column 0 of a .cc file,
//    to its closing brace in column 0; the code is formatted that way).

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/reference.h"

namespace sixdof {
namespace {

namespace fs = std::filesystem;

/// Files allowed over 400 lines: data tables of keys (one entry per key). None today.
const std::set<std::string> kLongDataTables = {};
/// Functions allowed over 80 lines (file:line of their first line is not stable, so by file):
/// the problem's key registry, one entry per key of problems/FORMAT.md.
const std::set<std::string> kLongDataFunctions = {"src/problem/problem_registry.cc"};

constexpr int kMaxFileLines = 400;
constexpr int kMaxFunctionLines = 80;

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// folder -> level, from README's layer line.
std::map<std::string, int> Layers() {
  std::map<std::string, int> level;
  for (const std::string& line : Lines(testing::SourceDir() / "README.md")) {
    if (line.rfind("    core -> ", 0) != 0) continue;
    std::stringstream levels(line);
    std::string token;
    int depth = 0;
    while (levels >> token) {
      if (token == "->") {
        ++depth;
        continue;
      }
      if (!token.empty() && token.back() == ',') token.pop_back();
      level[token] = depth;
    }
  }
  return level;
}

std::vector<fs::path> SourceFiles() {
  std::vector<fs::path> files;
  for (const char* root : {"src", "include"}) {
    for (const auto& e : fs::recursive_directory_iterator(testing::SourceDir() / root)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cc" || ext == ".h")) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The layer folder of a source file: src/<folder>/... or include/sixdof/<folder>/...
std::string FolderOf(const fs::path& file) {
  const fs::path rel = fs::relative(file, testing::SourceDir());
  auto it = rel.begin();
  const std::string root = (*it++).string();
  if (root == "include") ++it;  // sixdof
  return it->string();
}

TEST(Architecture, IncludesFollowTheLayersOfReadme) {
  const std::map<std::string, int> level = Layers();
  ASSERT_GT(level.size(), 8u) << "no layer line `    core -> ...` in README.md";
  const std::regex include(R"(^#include\s+\"(?:sixdof/)?([a-z_]+)/)");
  int checked = 0;
  for (const fs::path& file : SourceFiles()) {
    const std::string folder = FolderOf(file);
    ASSERT_TRUE(level.contains(folder)) << file << ": folder " << folder << " is not in README's layer line";
    const std::vector<std::string> lines = Lines(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::smatch m;
      if (!std::regex_search(lines[i], m, include)) continue;
      const std::string target = m[1];
      ++checked;
      ASSERT_TRUE(level.contains(target)) << file << ":" << i + 1 << ": includes unknown folder " << target;
      EXPECT_TRUE(target == folder || level.at(target) < level.at(folder))
          << file.string() << ":" << i + 1 << ": " << folder << " includes " << target
          << ", which is not to its left in README's layer line";
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(Architecture, NoFileOver400Lines) {
  for (const fs::path& file : SourceFiles()) {
    const std::string rel = fs::relative(file, testing::SourceDir()).generic_string();
    const int lines = static_cast<int>(Lines(file).size());
    if (kLongDataTables.contains(rel)) continue;
    EXPECT_LE(lines, kMaxFileLines) << rel << " has " << lines << " lines";
  }
}

/// Whether line i of a .cc file opens a function definition in column 0: a declaration that
/// starts there and whose first '{' (within the next 8 lines, before any ';') ends a line.
bool OpensFunction(const std::vector<std::string>& lines, std::size_t i) {
  const std::string& l = lines[i];
  if (l.empty() || !(std::isalpha(static_cast<unsigned char>(l[0])) || l[0] == '_')) return false;
  for (const char* word : {"namespace", "struct", "class", "enum", "extern", "using", "template <",
                           "static_assert", "typedef", "union"}) {
    if (l.rfind(word, 0) == 0 && l.find('(') == std::string::npos) return false;
  }
  if (l.rfind("namespace", 0) == 0 || l.rfind("struct", 0) == 0 || l.rfind("class", 0) == 0 ||
      l.rfind("enum", 0) == 0 || l.find('(') == std::string::npos) {
    return false;
  }
  for (std::size_t k = i; k < lines.size() && k < i + 8; ++k) {
    const std::string& t = lines[k];
    if (t.find(';') != std::string::npos && t.find('{') == std::string::npos) return false;
    const std::size_t last = t.find_last_not_of(" \t");
    if (last != std::string::npos && t[last] == '{') return true;
    if (k > i && (t.empty() || t[0] == '}')) return false;
  }
  return false;
}

TEST(Architecture, NoFunctionOver80Lines) {
  int functions = 0;
  std::string longest;
  int longest_lines = 0;
  for (const fs::path& file : SourceFiles()) {
    if (file.extension() != ".cc") continue;
    const std::string name = fs::relative(file, testing::SourceDir()).generic_string();
    const std::vector<std::string> lines = Lines(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (!OpensFunction(lines, i)) continue;
      std::size_t end = i + 1;
      while (end < lines.size() && lines[end].rfind("}", 0) != 0) ++end;
      const int length = static_cast<int>(end - i + 1);
      ++functions;
      const std::string where = name + ":" + std::to_string(i + 1);
      if (!kLongDataFunctions.contains(name)) {
        EXPECT_LE(length, kMaxFunctionLines) << where << ": a function of " << length << " lines";
        if (length > longest_lines) {
          longest_lines = length;
          longest = where;
        }
      }
      i = end;
    }
  }
  std::printf("%d functions; the longest: %d lines at %s\n", functions, longest_lines, longest.c_str());
  EXPECT_GT(functions, 300);
}

}  // namespace
}  // namespace sixdof
