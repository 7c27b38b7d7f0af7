// OutputSet: files written as one set, into sub-folders, replacing earlier files, with no
// temporary left behind, and nothing written when a file cannot be.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sixdof/core/output_set.h"
#include "support/run_command.h"

namespace sixdof {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputSet, WritesEveryFileAndNoTemporary) {
  const fs::path dir = testing::FreshTempDir("output_set") / "result";
  OutputSet set(dir);
  set.Add("a.csv", "1,2\n");
  set.Add("plots/b.svg", "<svg/>");
  set.Add("a.csv", "3,4\n");  // replaces the first
  EXPECT_FALSE(fs::exists(dir));  // nothing before Commit
  const std::vector<fs::path> written = set.Commit();
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "3,4\n");
  EXPECT_EQ(testing::ReadFile(dir / "plots/b.svg"), "<svg/>");
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.csv", "plots", "plots/b.svg"}));
  // A second set replaces the files.
  OutputSet again(dir);
  again.Add("a.csv", "5\n");
  again.Commit();
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "5\n");
}

TEST(OutputSet, AFileThatCannotBeWrittenLeavesThePreviousFiles) {
  const fs::path dir = testing::FreshTempDir("output_set_fail");
  std::ofstream(dir / "a.csv") << "old\n";
  std::ofstream(dir / "blocker") << "a file where a folder should be\n";
  OutputSet set(dir);
  set.Add("a.csv", "new\n");
  set.Add("blocker/b.csv", "x");
  EXPECT_ANY_THROW(set.Commit());
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "old\n");
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"a.csv", "blocker"}));
}

}  // namespace
}  // namespace sixdof
