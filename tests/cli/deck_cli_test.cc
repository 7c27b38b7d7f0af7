// `sixdof deck`: the hand-written decks run unchanged (one folder per run, listing.txt with the
// five formats), --to-toml writes problem files that reproduce the runs byte for byte, and a
// malformed card is exit 2 with nothing written.

#include <gtest/gtest.h>

#include <fstream>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

const char* const kDeck = "problems/legacy/finner_rolls.dat";

TEST(DeckCliTest, RunsEveryRunOfTheDeckIntoItsOwnFolder) {
  const auto out = FreshTempDir("deck_run");
  const CommandResult r = RunSixdof(std::string("deck ") + kDeck + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* run : {"run_1", "run_2"}) {
    for (const char* file : {"trajectory.csv", "listing.txt", "summary.json", "problem.resolved.toml"}) {
      EXPECT_TRUE(std::filesystem::exists(out / run / file)) << run << "/" << file;
    }
    const std::string listing = ReadFile(out / run / "listing.txt");
    for (const char* format : {"FORMAT 1", "FORMAT 2", "FORMAT 3", "FORMAT 4", "FORMAT 5"}) {
      EXPECT_NE(listing.find(format), std::string::npos) << run << " " << format;
    }
    const CsvTable t = CsvTable::Read(out / run / "trajectory.csv");
    EXPECT_GT(t.rows(), 100u);
    EXPECT_DOUBLE_EQ(t.Column("time_s").back(), 2.0);
    EXPECT_NE(ReadFile(out / run / "summary.json").find("\"method\": \"fnol3\""), std::string::npos);
  }
  // Run 2 selects the C_x table with 1.2 times the axial force: it ends slower.
  const CsvTable a = CsvTable::Read(out / "run_1" / "trajectory.csv");
  const CsvTable b = CsvTable::Read(out / "run_2" / "trajectory.csv");
  EXPECT_LT(b.Column("speed_earth_mps").back(), a.Column("speed_earth_mps").back());
  EXPECT_NE(r.output.find("run 2 (KY(2) = 2)"), std::string::npos) << r.output;
}

TEST(DeckCliTest, ToTomlWritesProblemsThatReproduceTheRuns) {
  const auto out = FreshTempDir("deck_toml");
  const CommandResult convert =
      RunSixdof(std::string("deck --to-toml ") + kDeck + " --out " + out.string());
  ASSERT_EQ(convert.exit_code, 0) << convert.output;
  ASSERT_TRUE(std::filesystem::exists(out / "run_1.toml"));
  ASSERT_TRUE(std::filesystem::exists(out / "run_2.toml"));
  const auto deck_out = FreshTempDir("deck_toml_deck");
  ASSERT_EQ(RunSixdof(std::string("deck ") + kDeck + " --quiet --out " + deck_out.string()).exit_code,
            0);
  for (const char* run : {"run_1", "run_2"}) {
    const auto run_out = FreshTempDir(std::string("deck_toml_") + run);
    const CommandResult r = RunSixdof("run " + (out / (std::string(run) + ".toml")).string() +
                                      " --quiet --out " + run_out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(ReadFile(run_out / "trajectory.csv"), ReadFile(deck_out / run / "trajectory.csv"))
        << run;
  }
  // The hand-written equivalent of run 1 gives the same bytes too.
  const auto hand = FreshTempDir("deck_toml_hand");
  ASSERT_EQ(RunSixdof("run problems/legacy/finner_rolls_run1.toml --quiet --out " + hand.string())
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(hand / "trajectory.csv"), ReadFile(deck_out / "run_1" / "trajectory.csv"));
}

TEST(DeckCliTest, AMalformedCardIsExitTwoWithNothingWritten) {
  const auto dir = FreshTempDir("deck_bad");
  std::string text = ReadFile(SourceDir() / "problems" / "legacy" / "finner_memtab.dat");
  const auto at = text.find("  1.000000E-03");  // Y(207), the initial step
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "  1.000000E-O3");
  std::ofstream(dir / "bad.dat") << text;
  const auto out = dir / "out";
  const CommandResult r = RunSixdof("deck " + (dir / "bad.dat").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("(Y(207))"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("columns 29-42"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected 5E14.6 field: a number"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  const CommandResult missing = RunSixdof("deck " + (dir / "none.dat").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
}

}  // namespace
}  // namespace sixdof::testing
