// Coefficient table input: long-format CSV and MEMTAB cards (NOLTR 64-225 Appendix A item 7).

#include "sixdof/problem/table_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "sixdof/core/error.h"
#include "sixdof/math/table.h"
#include "support/input_messages.h"
#include "support/temp_dir.h"

namespace sixdof {
namespace {

using testing::Contains;

/// This file's temporary folder.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("table_io") {}
};

// ----------------------------------------------------------------------------------------------
// CSV

double Cy(double mach, double aoa, double roll) { return 0.1 * mach - 0.02 * aoa + 0.001 * roll; }

TEST(ReadTableCsvTest, ReadsRowsInAnyOrder) {
  const std::vector<double> mach = {0.8, 1.2, 2.0};
  const std::vector<double> aoa = {0.0, 4.0, 10.0, 20.0};
  const std::vector<double> roll = {0.0, 45.0};
  std::vector<std::string> rows;
  for (double m : mach) {
    for (double a : aoa) {
      for (double r : roll) {
        char line[128];
        std::snprintf(line, sizeof line, "%g, %g ,%g,%.17g,text %g", m, a, r, Cy(m, a, r), a);
        rows.push_back(line);
      }
    }
  }
  std::mt19937 rng(3);
  std::shuffle(rows.begin(), rows.end(), rng);
  std::string text = "# a comment before the header\n\nmach,total_aoa_deg,aero_roll_deg,cy,note\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    text += rows[i] + "\n";
    if (i == 5) text += "\n# comment between rows\n";
  }
  TempDir dir;
  const auto file = dir.Write("cy.csv", text);
  const Table t = ReadTableCsv(file, "cy", {"mach", "total_aoa_deg", "aero_roll_deg"}, "cy",
                               Interpolation::kLinear);
  EXPECT_EQ(t.name(), "cy");
  EXPECT_EQ(t.dimension(), 3);
  EXPECT_EQ(t.axes()[0], mach);
  EXPECT_EQ(t.axes()[1], aoa);
  EXPECT_EQ(t.axes()[2], roll);
  std::size_t k = 0;
  for (double m : mach) {
    for (double a : aoa) {
      for (double r : roll) EXPECT_EQ(t.values()[k++], Cy(m, a, r)) << m << " " << a << " " << r;
    }
  }
}

TEST(ReadTableCsvTest, AxisOrderFollowsTheArgumentAndCrlfQuotesAreFine) {
  TempDir dir;
  const auto file = dir.Write("t.csv",
                              "\"cx\",\"alpha\",\"mach\"\r\n"
                              "1.5,0,0.5\r\n"
                              "2.5,0,1.5\r\n"
                              "3.5,5,0.5\r\n"
                              "4.5,5,1.5\r\n");
  const Table t = ReadTableCsv(file, "cx", {"mach", "alpha"}, "cx", Interpolation::kLinear);
  EXPECT_EQ(t.axes()[0], (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(t.axes()[1], (std::vector<double>{0.0, 5.0}));
  EXPECT_EQ(t.values(), (std::vector<double>{1.5, 3.5, 2.5, 4.5}));
  EXPECT_DOUBLE_EQ(t.Evaluate(1.0, 2.5), 3.0);
}

std::vector<InputIssue> CsvIssues(const std::string& text,
                                  const std::vector<std::string>& axes = {"mach", "aoa"},
                                  const std::string& value = "cy") {
  TempDir dir;
  const auto file = dir.Write("bad.csv", text);
  try {
    ReadTableCsv(file, "cy", axes, value, Interpolation::kLinear);
  } catch (const InputError& e) {
    for (const InputIssue& issue : e.issues()) EXPECT_EQ(issue.file, file.string());
    return e.issues();
  }
  ADD_FAILURE() << "no InputError for\n" << text;
  return {};
}

TEST(ReadTableCsvTest, MissingFile) {
  try {
    ReadTableCsv("/nonexistent/dir/cy.csv", "cy", {"mach"}, "cy", Interpolation::kLinear);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, "/nonexistent/dir/cy.csv");
    EXPECT_TRUE(Contains(e.issues()[0].expected, "an existing CSV table file"));
    EXPECT_TRUE(Contains(e.what(), "/nonexistent/dir/cy.csv"));
  }
}

TEST(ReadTableCsvTest, MissingColumnNamesItAndTheHeaderLine) {
  const auto issues = CsvIssues("\n# c\nmach,alpha,cy\n0,0,1\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 3);
  EXPECT_EQ(issues[0].key_path, "cy column aoa");
  EXPECT_TRUE(Contains(issues[0].expected, "a column named 'aoa'"));
  EXPECT_TRUE(Contains(issues[0].expected, "columns: mach, alpha, cy"));
}

TEST(ReadTableCsvTest, NonNumericCellNamesLineColumnAndValue) {
  const auto issues = CsvIssues(
      "mach,aoa,cy\n"
      "0,0,1\n"
      "0,1,2\n"
      "1,zero,3\n"
      "1,1,nan\n");
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].line, 4);
  EXPECT_EQ(issues[0].key_path, "cy column aoa");
  EXPECT_EQ(issues[0].value, "zero");
  EXPECT_EQ(issues[0].expected, "a finite number");
  EXPECT_EQ(issues[1].line, 5);
  EXPECT_EQ(issues[1].key_path, "cy column cy");
  EXPECT_EQ(issues[1].value, "nan");
  EXPECT_TRUE(Contains(InputError(issues).what(), "bad.csv:4: cy column aoa = zero"));
}

TEST(ReadTableCsvTest, WrongCellCount) {
  const auto issues = CsvIssues("mach,aoa,cy\n0,0,1\n0,1\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 3);
  EXPECT_TRUE(Contains(issues[0].expected, "3 cells, as in the header on line 1"));
}

TEST(ReadTableCsvTest, DuplicateGridPointNamesBothLines) {
  const auto issues = CsvIssues(
      "mach,aoa,cy\n"
      "0,0,1\n"
      "0,1,2\n"
      "1,0,3\n"
      "0.0,1.0,2.5\n"
      "1,1,4\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 5);
  EXPECT_EQ(issues[0].value, "mach=0, aoa=1");
  EXPECT_TRUE(Contains(issues[0].expected, "also on line 3"));
}

TEST(ReadTableCsvTest, MissingGridPointNamesACombination) {
  const auto issues = CsvIssues(
      "mach,aoa,cy\n"
      "0,0,1\n"
      "0,1,2\n"
      "1,0,3\n"
      "2,1,4\n"
      "1,1,4\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(Contains(issues[0].expected, "3 x 2 = 6 grid points; 1 missing, e.g. mach=2, aoa=0"));
}

TEST(ReadTableCsvTest, FewerThanTwoDistinctValues) {
  const auto issues = CsvIssues("mach,aoa,cy\n0.5,0,1\n0.5,1,2\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key_path, "cy column mach");
  EXPECT_EQ(issues[0].value, "0.5");
  EXPECT_TRUE(Contains(issues[0].expected, "at least 2 distinct values of mach"));
  const auto empty = CsvIssues("mach,aoa,cy\n");
  ASSERT_EQ(empty.size(), 2u);
}

// ----------------------------------------------------------------------------------------------
// MEMTAB

// A hand-punched 3-variable table: N_1 = Mach (2 values), N_2 = angle of attack (2),
// N_3 = roll (7, on two cards), f(i, j, k) = 100 i + 10 j + k, written in the various forms
// that Fortran's E12.7 reads. Columns: |---------12|---------24|---------36| ...
const char* const kDeck3 =
    "    0    3    1    2    2    7\n"                                         // 1 control
    "          .5        1.5 \n"                                               // 2 N_1
    "          0.     1.0E+01\n"                                               // 3 N_2
    "          0.         15.     3.0E+01     4.5D+01      6.0+01        75.0\n"  // 4 N_3
    "        +90.                                                            SEQ00005\n"  // 5
    "          0.      1.0E00      .2E 01       3.0D0          4.        +5.0\n"   // 6
    "       6.0E0      1.0+01      0.11E2         12.  13.0000000    1.4E+001\n"   // 7
    "     15.0E00   1.6000E 1        1 0.     1.01E 2        102.  1.03000D+2\n"   // 8
    "       104.0    105.0000       106.0        110.        111.    1.12E+02\n"   // 9
    "        113.        114.        115.   1.16000E2\n";                          // 10

TEST(MemtabTest, ReadsAHandPunchedThreeVariableTableValueByValue) {
  int line = 1;
  const Table t = ParseMemtabTable(kDeck3, "deck.dat", &line, "cl");
  EXPECT_EQ(line, 11);
  EXPECT_EQ(t.name(), "cl");
  ASSERT_EQ(t.dimension(), 3);
  EXPECT_EQ(t.axes()[0], (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(t.axes()[1], (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(t.axes()[2], (std::vector<double>{0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0}));
  ASSERT_EQ(t.values().size(), 28u);
  std::size_t k = 0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int r = 0; r < 7; ++r) {
        EXPECT_DOUBLE_EQ(t.values()[k], 100.0 * i + 10.0 * j + r) << "value " << k + 1;
        ++k;
      }
    }
  }
  // FROMRA on it: f is linear in the indices, so e.g. Mach 1, aoa 5, roll 22.5 gives
  // 100 * 0.5 + 10 * 0.5 + 1.5 = 56.5.
  EXPECT_NEAR(t.Evaluate(1.0, 5.0, 22.5), 56.5, 1e-12);
}

// Blocks (the n_N values for one combination of the other variables) each starting a new card,
// negative numbers, and two tables in a row followed by the blank card ending the data.
const char* const kDeck2 =
    "JUNK BEFORE THE TABLES\n"                        // 1
    "    0    2    1    2    3\n"                     // 2 control
    "          0.          1.\n"                      // 3
    "          0.          2.          4.\n"          // 4
    "         -2.         -.5    -1.5E-01\n"          // 5 block 1, card ended early
    "          1.     2.5D+00        3.25\n"          // 6 block 2
    "    0    1    1    2\n"                          // 7 second table
    "         -1.          1.\n"                      // 8
    "          5.          7.\n"                      // 9
    "\n";                                             // 10 blank card

TEST(MemtabTest, ReadsBlocksOnTheirOwnCardsAndConsecutiveTables) {
  const std::vector<std::string> names = {"cm", "d"};
  int next = 0;
  const std::vector<Table> tables = ParseMemtabTables(kDeck2, "deck.dat", 2, names, &next);
  EXPECT_EQ(next, 10);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].name(), "cm");
  EXPECT_EQ(tables[0].values(), (std::vector<double>{-2.0, -0.5, -0.15, 1.0, 2.5, 3.25}));
  EXPECT_EQ(tables[1].name(), "d");
  EXPECT_EQ(tables[1].axes()[0], (std::vector<double>{-1.0, 1.0}));
  EXPECT_EQ(tables[1].values(), (std::vector<double>{5.0, 7.0}));
}

TEST(MemtabTest, RoundTripThroughTheWriter) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(-4000, 4000);
  const std::vector<std::vector<double>> axes = {
      {0.0, 0.5, 0.8, 0.95, 1.05, 1.2, 1.5, 2.0, 3.0}, {-4.0, 0.0, 2.5, 5.0, 10.0, 20.0, 40.0},
      {0.0, 22.5, 45.0}};
  std::vector<double> values(9 * 7 * 3);
  for (double& v : values) v = u(rng) / 64.0;  // exact in decimal, fits 12 columns
  values[3] = 1e-5;
  values[4] = -6.25e22;
  values[5] = 123456.789;
  const Table t("cn", axes, values, Interpolation::kMonotoneCubic);
  const std::string cards = FormatMemtabTable(t);
  std::size_t start = 0;
  int n_cards = 0;
  while (start < cards.size()) {
    const std::size_t end = cards.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    EXPECT_LE(end - start, 72u);
    start = end + 1;
    ++n_cards;
  }
  // 1 control + 2 + 2 + 1 breakpoint cards + ceil(189 / 6) = 32 value cards.
  EXPECT_EQ(n_cards, 1 + 5 + 32);
  EXPECT_EQ(cards.substr(0, cards.find('\n')), "    0    3    1    9    7    3");
  int line = 1;
  const Table back = ParseMemtabTable(cards, "written", &line, "cn", Interpolation::kMonotoneCubic);
  EXPECT_EQ(line, n_cards + 1);
  EXPECT_EQ(back.axes(), t.axes());
  EXPECT_EQ(back.values(), t.values());
  EXPECT_EQ(back.mode(), Interpolation::kMonotoneCubic);
}

TEST(MemtabTest, WriterRoundsNumbersThatDoNotFitTwelveColumns) {
  const std::vector<double> values = {1.0 / 3.0,        -2.0 / 3.0,      std::sqrt(2.0) * 1e-7,
                                      -std::acos(-1.0) * 1e200, 6.02214076e23, -1.0e-300};
  const Table t("f", {{0, 1, 2, 3, 4, 5}}, values);
  int line = 1;
  const Table back = ParseMemtabTable(FormatMemtabTable(t), "written", &line, "f");
  for (std::size_t k = 0; k < values.size(); ++k) {
    EXPECT_NEAR(back.values()[k], values[k], 1e-5 * std::abs(values[k])) << k;
  }
  EXPECT_NEAR(back.values()[0], 1.0 / 3.0, 1e-10);  // 0.3333333333: 10 digits
}

/// The single issue of the InputError that parsing `deck` throws.
InputIssue MemtabIssue(const std::string& deck, int first_line = 1) {
  int line = first_line;
  try {
    ParseMemtabTable(deck, "deck.dat", &line, "cx");
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].file, "deck.dat");
    return e.issues()[0];
  }
  ADD_FAILURE() << "no InputError for\n" << deck;
  return {};
}

TEST(MemtabErrorTest, ControlCard) {
  const std::string rest = "          0.          1.\n          1.          2.\n";
  InputIssue i = MemtabIssue("    1    1    1    2\n" + rest);
  EXPECT_EQ(i.line, 1);
  EXPECT_EQ(i.key_path, "cx card 1 columns 1-5 (L)");
  EXPECT_EQ(i.value, "'    1'");
  EXPECT_EQ(i.expected, "L=0 all cases");

  i = MemtabIssue("    0    1    2    2\n" + rest);
  EXPECT_EQ(i.key_path, "cx card 1 columns 11-15 (M)");
  EXPECT_TRUE(Contains(i.expected, "M=1"));

  i = MemtabIssue("    0    1    1    1\n" + rest);
  EXPECT_EQ(i.key_path, "cx card 1 columns 16-20 (n_1)");
  EXPECT_TRUE(Contains(i.expected, "n_i >= 2"));

  i = MemtabIssue("    0    5    1    2    2    2    2    2\n");
  EXPECT_EQ(i.key_path, "cx card 1 columns 6-10 (N)");
  EXPECT_TRUE(Contains(i.expected, "1 to 4"));

  i = MemtabIssue("    0    1    1    2    2\n" + rest);  // an n_2 for N = 1
  EXPECT_EQ(i.key_path, "cx card 1 columns 21-25");
  EXPECT_TRUE(Contains(i.expected, "blank: N = 1 uses columns 1-20"));

  i = MemtabIssue("    0    1         2\n" + rest);  // M blank
  EXPECT_EQ(i.key_path, "cx card 1 columns 11-15 (M)");
  EXPECT_TRUE(Contains(i.expected, "14I5 field: an integer"));

  i = MemtabIssue("    0 1   1    2\n" + rest);  // N punched left-justified: Fortran reads 100
  EXPECT_EQ(i.key_path, "cx card 1 columns 6-10 (N)");
  EXPECT_TRUE(Contains(i.expected, "right-justified"));

  i = MemtabIssue("    0    x    1    2\n" + rest);
  EXPECT_TRUE(Contains(i.expected, "14I5 field: an integer"));

  // A blank L reads as 0 (Fortran), the only value allowed.
  int line = 1;
  EXPECT_EQ(ParseMemtabTable("         1    1    2\n" + rest, "deck.dat", &line, "cx").dimension(),
            1);
}

TEST(MemtabErrorTest, BreakpointCards) {
  // Line numbers count from the start of the text, the table starting on line 3.
  const std::string head = "header\nheader\n    0    2    1    2    3\n";
  InputIssue i = MemtabIssue(head + "          0.       1.x3 \n", 3);
  EXPECT_EQ(i.line, 4);
  EXPECT_EQ(i.key_path, "cx card 4 columns 13-24 (variable 1 breakpoint 2 of 2)");
  EXPECT_EQ(i.value, "'       1.x3 '");
  EXPECT_EQ(i.expected, "6E12.7 field: a number");
  EXPECT_TRUE(Contains(InputError(i).what(), "deck.dat:4: cx card 4 columns 13-24"));

  i = MemtabIssue(head + "          0.          1.\n          0.          2.          2.\n", 3);
  EXPECT_EQ(i.key_path, "cx card 5 columns 25-36 (variable 2 breakpoint 3 of 3)");
  EXPECT_TRUE(Contains(i.expected, "breakpoints strictly increasing"));
  EXPECT_TRUE(Contains(i.expected, "2 on card 5 columns 13-24"));

  i = MemtabIssue(head + "          0.          1.          0.          2.          4.\n", 3);
  EXPECT_EQ(i.key_path, "cx card 4 columns 25-36");
  EXPECT_TRUE(Contains(i.expected, "may not appear on the same card"));

  i = MemtabIssue(head + "          0.                    1.\n", 3);  // blank field 2
  EXPECT_EQ(i.key_path, "cx card 4 columns 13-24 (variable 1 breakpoint 2 of 2)");
  EXPECT_TRUE(Contains(i.expected, "6E12.7 field: a number"));

  i = MemtabIssue(head + "          0.           1\n", 3);
  EXPECT_TRUE(Contains(i.expected, "decimal point"));

  i = MemtabIssue(head + "          0.1.0E+01     \n", 3);
  EXPECT_EQ(i.key_path, "cx card 4 columns 13-24 (variable 1 breakpoint 2 of 2)");
  EXPECT_TRUE(Contains(i.expected, "right-justified"));

  i = MemtabIssue(head + "          0.\t1.\n", 3);
  EXPECT_TRUE(Contains(i.expected, "tab"));

  i = MemtabIssue(head + "          0.     1.0E999\n", 3);
  EXPECT_TRUE(Contains(i.expected, "range"));

  i = MemtabIssue(head + "          0.          1.\n", 3);  // text ends
  EXPECT_EQ(i.key_path, "cx card 5");
  EXPECT_TRUE(Contains(i.expected, "breakpoints of variable 2"));
  EXPECT_TRUE(Contains(i.expected, "ends after line 4"));
}

TEST(MemtabErrorTest, ValueCards) {
  const std::string head =
      "    0    2    1    2    3\n          0.          1.\n          0.          2.          4.\n";
  InputIssue i =
      MemtabIssue(head + "          1.          2.                      4.          5.\n");
  EXPECT_EQ(i.line, 4);
  EXPECT_EQ(i.key_path, "cx card 4 columns 25-36 (value 3 of 6, at breakpoints 1, 3)");
  EXPECT_TRUE(Contains(i.expected, "6E12.7 field: a number"));

  // A block ended early, then more numbers on the same card.
  i = MemtabIssue(head + "          1.          2.          3.                      5.\n");
  EXPECT_EQ(i.key_path, "cx card 4 columns 49-60");
  EXPECT_TRUE(Contains(i.expected, "blank"));

  // Too many values on the table's last card.
  i = MemtabIssue(head +
                  "          1.          2.          3.\n"
                  "          4.          5.          6.          7.\n");
  EXPECT_EQ(i.key_path, "cx card 5 columns 37-48");
  EXPECT_TRUE(Contains(i.expected, "6 values end in the previous field"));

  // Values missing at the end of the text, and a blank card among the values.
  i = MemtabIssue(head + "          1.          2.          3.\n");
  EXPECT_EQ(i.key_path, "cx card 5");
  EXPECT_TRUE(Contains(i.expected, "function values (3 of 6 read)"));
  i = MemtabIssue(head +
                  "          1.          2.          3.\n"
                  "\n"
                  "          4.          5.          6.\n");
  EXPECT_EQ(i.key_path, "cx card 5 columns 1-12 (value 4 of 6, at breakpoints 2, 1)");
}

}  // namespace
}  // namespace sixdof
