#include "support/format_page_check.h"

#include <cstdlib>
#include <fstream>

#include "sixdof/input/format_page.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

/// The first line where two texts differ, for the message.
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::size_t line = 1, i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) line += a[i++] == '\n' ? 1 : 0;
  const auto line_of = [&](const std::string& text) {
    const std::size_t begin = text.rfind('\n', i == 0 ? 0 : i - 1);
    const std::size_t start = begin == std::string::npos ? 0 : begin + 1;
    return text.substr(start, text.find('\n', start) - start);
  };
  return "line " + std::to_string(line) + ": the page has\n  " + line_of(a) +
         "\nthe registry gives\n  " + line_of(b);
}

}  // namespace

::testing::AssertionResult FormatPageMatches(const std::string& page, const Schema& schema) {
  const std::filesystem::path path = SourceDir() / page;
  const std::string text = ReadFile(path);
  if (text.empty()) return ::testing::AssertionFailure() << "cannot read " << path;
  std::vector<std::string> problems;
  const std::string regenerated = RegenerateFormatPage(text, schema, &problems);
  if (regenerated == text && problems.empty()) return ::testing::AssertionSuccess();
  const char* update = std::getenv("SIXDOF_UPDATE_FORMAT_PAGES");
  if (update != nullptr && std::string(update) == "1") {
    std::ofstream(path, std::ios::binary) << regenerated;
    return ::testing::AssertionSuccess() << page << " rewritten";
  }
  auto failure = ::testing::AssertionFailure();
  failure << page << " does not document the registry of " << schema.name << " files:\n";
  for (const std::string& problem : problems) failure << "  " << problem << "\n";
  if (regenerated != text) failure << FirstDifference(text, regenerated) << "\n";
  return failure << "Regenerate its key tables from the registry with\n"
                 << "  SIXDOF_UPDATE_FORMAT_PAGES=1 ctest --test-dir build -R FormatPage\n"
                 << "then review the diff (and describe new keys in the page's prose).";
}

}  // namespace sixdof::testing
