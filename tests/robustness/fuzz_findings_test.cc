// Inputs the fuzz campaign (tests/fuzz, README "Fuzzing and sanitizers") found to crash, kept
// as regression tests: each must be an InputError (a message, exit 2), nothing else.

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/input/document.h"
#include "sixdof/optimization/load_optimization.h"

namespace sixdof::testing {
namespace {

TEST(FuzzFindings, AProblemReferenceOfTheWrongTypeIsAnInputError) {
  // optimization_fuzz, crash-df2a3517: `problem = 100.0` left an empty reference, and
  // std::filesystem::absolute("") threw filesystem_error out of the loader (a file read from
  // the current folder: the referring file had no folder part).
  const std::string text =
      "[optimization]\nname = \"finner_range\"\nproblem  = 100.0\n\n[[objective]]\nupper = 1.0\n";
  try {
    (void)ParseOptimization(text, "optimize.toml", {}, "");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("optimize.toml:3: optimization.problem = 100.0: expected a problem file"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("directory"), std::string::npos) << message;  // the folder is not read
  }
}

TEST(FuzzFindings, ANonWhitespaceCodePointWhereTomlAllowsWhitespaceIsASyntaxIssue) {
  // problem_fuzz crash-9a90e4d8, montecarlo_fuzz crash-d34ab0a8, optimization_fuzz
  // crash-137ad5f0 (UBSan, "execution reached an unreachable program point" in toml++ 3.3's
  // is_non_ascii_horizontal_whitespace for U+0160, U+03A2, U+0388; src/input/toml_document.cc):
  // a code point of each affected range (U+00A1..U+0499, U+2C5E..U+3057, U+FB26..U+FEFE) where
  // whitespace may come is the syntax issue of its line, as is the non-ASCII whitespace that
  // TOML does not allow either (U+3000, U+00A0; whitespace is tab and space).
  const std::pair<const char*, int> cases[] = {
      {"\xC5\xA0", 1},           {"x = 1\n\xCE\xA2\n", 2},       {"x = 1 \xC2\xB0\n", 1},
      {"x = 1\xE2\xBC\x80\n", 1}, {"x = 1\xEF\xAC\xB0\n", 1},  {"x = 1\xE3\x80\x80\n", 1},
      {"x = 1\xC2\xA0\n", 1}};
  for (const auto& [text, line] : cases) {
    const InputDocument document = ParseInputDocument(text, "p.toml");
    ASSERT_TRUE(document.syntax_issue) << text;
    EXPECT_EQ(document.syntax_issue->file, "p.toml");
    EXPECT_EQ(document.syntax_issue->line, line) << text;
  }
}

}  // namespace
}  // namespace sixdof::testing
