// listing.txt (legacy/legacy_listing.h): Fortran field editing, the input echo, pages of 45
// lines in the five formats of Table 12, and TERM's [l_B][l_B]^T print every KY(10) steps.

#include "sixdof/legacy/legacy_listing.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "legacy/fortran_format.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/legacy/legacy_deck.h"
#include "sixdof/simulation/simulate.h"
#include "support/reference.h"

namespace sixdof {
namespace {

TEST(FortranFormatTest, EditsLikeFortran) {
  EXPECT_EQ(deck::FormatE(0.0, 13, 4), "   0.0000E+00");
  EXPECT_EQ(deck::FormatE(-0.0, 13, 4), "   0.0000E+00");
  EXPECT_EQ(deck::FormatE(-1.23456, 17, 7), "   -1.2345600E+00");
  EXPECT_EQ(deck::FormatE(2.5e-120, 13, 4), "   2.5000-120");  // |exponent| > 99: no E
  EXPECT_EQ(deck::FormatE(1.0, 5, 4), "*****");
  EXPECT_EQ(deck::FormatI(101564, 10), "    101564");
  EXPECT_EQ(deck::FormatI(1234567, 3), "***");
  deck::Printer p;
  p.Record("1NEW PAGE");
  p.Record("0DOUBLE");
  p.Record(" SINGLE");
  EXPECT_EQ(p.text(), "\fNEW PAGE\n\nDOUBLE\nSINGLE\n");
}

struct ListedRun {
  LegacyDeck deck;
  SimulationResult<double> result;
  std::string listing;
};

ListedRun ListRun(const char* file, int run) {
  ListedRun l{LoadLegacyDeck(testing::SourceDir() / "problems" / "legacy" / file), {}, {}};
  const DeckRun& r = l.deck.runs[static_cast<std::size_t>(run)];
  Scenario<double> s = BuildScenario<double>(r.spec);
  s.output.every_steps = DeckSampleStride(r);
  l.result = Simulate(s);
  l.listing = FormatDeckListing(l.deck, r, s.model, l.result);
  return l;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(LegacyListingTest, PagesOfFortyFiveLinesInTheFiveFormats) {
  const ListedRun l = ListRun("finner_rolls.dat", 0);
  ASSERT_TRUE(l.result.ok());
  const std::vector<std::string> lines = Lines(l.listing);
  const long steps = l.result.stats.steps;
  const long printed = steps / 10 + 2;  // every KY(9) = 10 steps, the first and the last
  const long pages = (printed + 44) / 45;
  int format_headers[6] = {0, 0, 0, 0, 0, 0};
  std::vector<int> lines_per_block;
  int block = -1;
  for (const std::string& line : lines) {
    const auto at = line.find("FORMAT ");
    if (line.rfind("  RUN   1", 0) == 0 && at != std::string::npos) {
      ++format_headers[std::atoi(line.c_str() + at + 7)];
      lines_per_block.push_back(0);
      block = static_cast<int>(lines_per_block.size()) - 1;
    } else if (block >= 0 && line.size() > 13 && line[8] == 'E') {
      ++lines_per_block[static_cast<std::size_t>(block)];  // a data line: 1PE13.4 first
    }
  }
  for (int f = 1; f <= 5; ++f) EXPECT_EQ(format_headers[f], pages) << "format " << f;
  long total = 0;
  for (std::size_t b = 0; b < lines_per_block.size(); ++b) {
    EXPECT_LE(lines_per_block[b], 45);
    if (b % 5 == 0) total += lines_per_block[b];
  }
  EXPECT_EQ(total, printed);
  // The report's headings and units (Table 12).
  for (const char* heading : {"GAMMA E", "(LB/FT2)", "ALPHA-", "PHI PRI", "(RAD/SEC)", "RTAU",
                              "PHIDOT", "(FT-LB)", "DDXR", "(FT/SEC2)", "PAGE   1"}) {
    EXPECT_NE(l.listing.find(heading), std::string::npos) << heading;
  }
  // The first line of format 1 is the launch: h = 500 ft, V_E = 2400 ft/s, gamma_E = 20 deg.
  const auto first = l.listing.find("  0.0000E+00    5.0000000E+02    2.4000000E+03");
  EXPECT_NE(first, std::string::npos);
  EXPECT_NE(l.listing.find("2.0000000E+01", first), std::string::npos);
}

TEST(LegacyListingTest, InputEchoAndOrthogonalityPrint) {
  const ListedRun l = ListRun("finner_rolls.dat", 0);
  const std::vector<std::string> lines = Lines(l.listing);
  // MAIN's echo: KY(1), KY(2) in 10I10, KY(3)-KY(JO), Y(200)-Y(238) in 1P5E17.6, new page.
  ASSERT_GE(lines.size(), 30u);
  EXPECT_EQ(lines[1], "    101564         1");
  EXPECT_EQ(lines[3].substr(0, 20), "         2        19");
  EXPECT_NE(l.listing.find("     0.000000E+00     2.000000E+00     3.000000E+01"),
            std::string::npos);
  // TERM's [l_B][l_B]^T (1X, 1P9E13.5) after every KY(10) = 50 steps: the identity.
  int prints = 0;
  for (const std::string& line : lines) {
    if (line.size() == 9 * 13 && line.substr(0, 13) == "  1.00000E+00") {
      ++prints;
      EXPECT_EQ(line.substr(52, 13), "  1.00000E+00") << line;
      EXPECT_EQ(line.substr(104, 13), "  1.00000E+00") << line;
    }
  }
  EXPECT_EQ(prints, l.result.stats.steps / 50);
}

TEST(LegacyListingTest, PrintedSamplesAreEveryKy9Steps) {
  const ListedRun l = ListRun("finner_memtab.dat", 0);  // KY(9) = 5, no [l_B] print
  const DeckRun& run = l.deck.runs[0];
  EXPECT_EQ(DeckSampleStride(run), 5);
  const SimulationResult<double> printed = DeckPrintedSamples(run, l.result, 5);
  EXPECT_EQ(printed.samples.size(), l.result.samples.size());
  EXPECT_EQ(static_cast<long>(printed.samples.size()), l.result.stats.steps / 5 + 2);
  // A stride finer than KY(9) (the [l_B] print's) keeps only the KY(9) multiples.
  DeckRun finer = run;
  finer.ky[9] = 10;
  const SimulationResult<double> half = DeckPrintedSamples(finer, l.result, 5);
  EXPECT_EQ(static_cast<long>(half.samples.size()), l.result.stats.steps / 10 + 2);
}

}  // namespace
}  // namespace sixdof
