// Issue #15 items 2 and 7 through the CLI: concurrent runs into one --out never mix their
// files (a second writer is refused while the first runs), a reused --out keeps no stale file
// of the previous result, and a folder sixdof did not write is refused with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

const char* const kFinner = "problems/basic_finner/problem.toml";

/// The termination time written in summary.json ("termination_time_s": ...).
double SummaryTermination(const fs::path& dir) {
  const std::string text = ReadFile(dir / "summary.json");
  const std::string key = "\"termination_time_s\": ";
  const std::size_t at = text.find(key);
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + key.size()));
}

TEST(OutputFolder, ConcurrentRunsIntoOneFolderNeverMixTheirFiles) {
  const fs::path out = FreshTempDir("concurrent") / "result";
  int refused = 0;
  for (int pair = 0; pair < 6; ++pair) {
    // Two runs of different lengths start together; each prints its exit code.
    const std::string a = "run " + std::string(kFinner) + " --quiet --set termination.time_s=1.5 --out " + out.string();
    const std::string b = "run " + std::string(kFinner) + " --quiet --set termination.time_s=1.2 --out " + out.string();
    const std::string cli = "'" + CliPath().string() + "' ";
    const std::string cd = "cd '" + SourceDir().string() + "' && ";
    const CommandResult both = RunCommand("{ (" + cd + cli + a + " 2>&1; echo A=$?) & (" + cd + cli + b +
                                          " 2>&1; echo B=$?); wait; }");
    const bool a_ok = both.output.find("A=0") != std::string::npos;
    const bool b_ok = both.output.find("B=0") != std::string::npos;
    const bool a_refused = both.output.find("A=2") != std::string::npos;
    const bool b_refused = both.output.find("B=2") != std::string::npos;
    ASSERT_TRUE((a_ok || a_refused) && (b_ok || b_refused) && (a_ok || b_ok)) << both.output;
    if (a_refused || b_refused) {
      ++refused;
      EXPECT_NE(both.output.find("another sixdof process is writing"), std::string::npos) << both.output;
    }
    // Whatever the timing, the folder holds one run's complete set.
    const CsvTable trajectory = CsvTable::Read(out / "trajectory.csv");
    const double last = trajectory.Column("time_s").back();
    EXPECT_EQ(last, SummaryTermination(out)) << both.output;
    EXPECT_TRUE(last == 1.5 || last == 1.2) << last;
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_NE(e.path().filename().string().rfind(".trajectory", 0), 0u) << "temporary left: " << e.path();
  }
  std::printf("concurrent pairs: %d of 6 had a writer refused (the rest did not overlap)\n", refused);
}

TEST(OutputFolder, AReusedFolderKeepsNoStaleFile) {
  const fs::path out = FreshTempDir("stale") / "result";
  ASSERT_EQ(RunSixdof("run " + std::string(kFinner) + " --resonance --quiet --set termination.time_s=0.5 --out " +
                      out.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "resonance.csv"));
  ASSERT_EQ(RunSixdof("run " + std::string(kFinner) + " --quiet --set termination.time_s=0.5 --out " + out.string())
                .exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "resonance.csv"));
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));

  // A deck of two runs, then the same folder for a deck of one: run_2/ goes.
  const fs::path decks = FreshTempDir("stale_deck") / "result";
  ASSERT_EQ(RunSixdof("deck problems/legacy/finner_rolls.dat --quiet --out " + decks.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(decks / "run_2" / "listing.txt"));
  ASSERT_EQ(RunSixdof("deck problems/legacy/finner_memtab.dat --quiet --out " + decks.string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(decks / "run_2"));
  EXPECT_TRUE(fs::exists(decks / "run_1" / "listing.txt"));
}

TEST(OutputFolder, AFolderSixdofDidNotWriteIsRefused) {
  const fs::path out = FreshTempDir("foreign");
  std::ofstream(out / "notes.txt") << "my own file\n";
  const CommandResult r = RunSixdof("run problems/demo/finner_coast.toml --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not empty and holds no sixdof result"), std::string::npos) << r.output;
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace sixdof::testing
