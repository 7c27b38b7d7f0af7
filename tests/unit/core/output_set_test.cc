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
  EXPECT_EQ(Names(dir), (std::vector<std::string>{".sixdof-outputs", "a.csv", "plots", "plots/b.svg"}));
  // A second set replaces the files.
  OutputSet again(dir);
  again.Add("a.csv", "5\n");
  again.Commit();
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "5\n");
}

TEST(OutputSet, AFileThatCannotBeWrittenLeavesThePreviousFiles) {
  const fs::path dir = testing::FreshTempDir("output_set_fail") / "result";
  OutputSet first(dir);
  first.Add("a.csv", "old\n");
  first.Add("blocker", "a file where a folder should be\n");
  first.Commit();
  OutputSet set(dir);
  set.Add("a.csv", "new\n");
  set.Add("blocker/b.csv", "x");
  EXPECT_ANY_THROW(set.Commit());
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "old\n");
  EXPECT_EQ(Names(dir), (std::vector<std::string>{".sixdof-outputs", "a.csv", "blocker"}));
}

// Issue #15 item 7: a reused folder keeps no stale file of the previous result.
TEST(OutputSet, StaleFilesOfThePreviousResultAreRemoved) {
  const fs::path dir = testing::FreshTempDir("output_set_stale") / "result";
  OutputSet first(dir);
  first.Add("trajectory.csv", "1\n");
  first.Add("resonance.csv", "2\n");
  first.Add("run_3/listing.txt", "3\n");
  first.Commit();
  fs::create_directories(dir / "plots");
  std::ofstream(dir / "plots" / "figure.png") << "another result's file\n";
  OutputSet second(dir);
  second.Add("trajectory.csv", "4\n");
  second.Commit();
  EXPECT_EQ(Names(dir), (std::vector<std::string>{".sixdof-outputs", "plots", "plots/figure.png",
                                                  "trajectory.csv"}));
}

// A folder sixdof did not write is refused, and nothing in it changes.
TEST(OutputSet, AForeignFolderIsRefused) {
  const fs::path dir = testing::FreshTempDir("output_set_foreign");
  std::ofstream(dir / "thesis.tex") << "mine\n";
  OutputSet set(dir);
  set.Add("trajectory.csv", "1\n");
  EXPECT_THROW(set.Commit(), OutputFolderError);
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"thesis.tex"}));
  // As files only (sixdof measure --out FILE), the folder may hold other files.
  OutputSet file(dir, OutputSet::Ownership::kFiles);
  file.Add("m.csv", "time_s\n");
  file.Commit();
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"m.csv", "thesis.tex"}));
}

// Issue #15 item 2: a second writer of the same folder is refused while the first holds it.
TEST(OutputSet, ASecondWriterIsRefused) {
  const fs::path dir = testing::FreshTempDir("output_set_lock") / "result";
  OutputSet first(dir);
  first.Lock();
  OutputSet second(dir);
  second.Add("a.csv", "x");
  try {
    second.Commit();
    ADD_FAILURE() << "the second writer was not refused";
  } catch (const OutputFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("another sixdof process"), std::string::npos) << e.what();
  }
  first.Add("a.csv", "first");
  first.Commit();
  EXPECT_EQ(testing::ReadFile(dir / "a.csv"), "first");
}

}  // namespace
}  // namespace sixdof
