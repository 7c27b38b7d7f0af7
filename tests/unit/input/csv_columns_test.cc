// The one CSV reader: its line splitter, skipped lines, header, number rule and columns, as
// the tables, soundings, wind files, measurements, thrust curves and plots read them.

#include "sixdof/input/csv_columns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/core/error.h"

namespace sixdof {
namespace {

using Cells = std::vector<std::string>;

TEST(SplitCsvLineTest, CommasBlanksAndCarriageReturn) {
  EXPECT_EQ(SplitCsvLine("a,b,c"), (Cells{"a", "b", "c"}));
  EXPECT_EQ(SplitCsvLine("  a ,\tb\t, c  "), (Cells{"a", "b", "c"}));
  EXPECT_EQ(SplitCsvLine("time_s,x_m\r"), (Cells{"time_s", "x_m"}));
  EXPECT_EQ(SplitCsvLine("1, 2 \r"), (Cells{"1", "2"}));
}

TEST(SplitCsvLineTest, EmptyCells) {
  EXPECT_EQ(SplitCsvLine(""), (Cells{""}));
  EXPECT_EQ(SplitCsvLine("   "), (Cells{""}));
  EXPECT_EQ(SplitCsvLine(","), (Cells{"", ""}));
  EXPECT_EQ(SplitCsvLine("1,,3,"), (Cells{"1", "", "3", ""}));
  EXPECT_EQ(SplitCsvLine("1, ,3"), (Cells{"1", "", "3"}));
}

TEST(SplitCsvLineTest, Quotes) {
  EXPECT_EQ(SplitCsvLine("\"a,b\",c"), (Cells{"a,b", "c"}));
  EXPECT_EQ(SplitCsvLine("\"say \"\"hi\"\"\",2"), (Cells{"say \"hi\"", "2"}));
  EXPECT_EQ(SplitCsvLine(" \"mach\" , \"cx\" "), (Cells{"mach", "cx"}));
  EXPECT_EQ(SplitCsvLine("\"\",x"), (Cells{"", "x"}));
  EXPECT_EQ(SplitCsvLine("\"open,to the end"), (Cells{"open,to the end"}));
}

TEST(SplitCsvLineTest, TheQuoteFreeShortcutFollowsTheRecordRule) {
  // A line without quotes or line-break characters is split by a shortcut; every line, with
  // or without them, must split as ReadCsvRecord reads the same characters.
  std::mt19937 random(14);
  const std::string alphabet = "ab1.,, \t\"\r#+-";
  std::uniform_int_distribution<std::size_t> length(0, 24), pick(0, alphabet.size() - 1);
  int shortcut_lines = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string line(length(random), ' ');
    for (char& c : line) c = alphabet[pick(random)];
    if (trial % 2 == 0) std::erase_if(line, [](char c) { return c == '"' || c == '\r'; });
    if (line.find_first_of("\"\r") == std::string::npos) ++shortcut_lines;
    std::istringstream in(line);
    Cells expected;
    ReadCsvRecord(in, &expected);
    ASSERT_EQ(SplitCsvLine(line), expected) << "line '" << line << "'";
  }
  EXPECT_GT(shortcut_lines, 10000);
}

TEST(CsvLinesTest, SkippedLinesAndTheHeader) {
  EXPECT_TRUE(IsCsvSkippedLine(""));
  EXPECT_TRUE(IsCsvSkippedLine(" \t\r"));
  EXPECT_TRUE(IsCsvSkippedLine("  # a comment"));
  EXPECT_FALSE(IsCsvSkippedLine("mach,cx"));
  EXPECT_FALSE(IsCsvSkippedLine(","));
  const std::vector<std::string_view> lines = {"# made by hand", "", "mach,cx", "0.5,1"};
  EXPECT_EQ(FindCsvHeader(lines), 2u);
  const std::vector<std::string_view> none = {"# only", "   "};
  EXPECT_EQ(FindCsvHeader(none), none.size());
}

TEST(ParseFiniteNumberTest, WholeFiniteNumbersOnly) {
  double v = 0.0;
  EXPECT_TRUE(ParseFiniteNumber("1.5", &v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(ParseFiniteNumber("+2e3", &v));
  EXPECT_EQ(v, 2000.0);
  EXPECT_TRUE(ParseFiniteNumber("-0.25", &v));
  EXPECT_EQ(v, -0.25);
  for (const char* bad : {"", "+", "+-1", "1.5x", " 1", "nan", "inf", "1e999", "NA"}) {
    EXPECT_FALSE(ParseFiniteNumber(bad, &v)) << bad;
  }
}

TEST(ReadCsvColumnsTest, RequestedColumnsQuotedHeaderAndBlankCells) {
  const std::vector<std::string_view> lines = {"# comment", "\"mach\",note,cx\r", "0.5,\"a, b\",1\r",
                                               "", "1.0,x,\r"};
  const CsvColumns c = ReadCsvColumns(lines, "t.csv", "cx",
                                      {{"mach"}, {"cx", true, true}, {"cy", false}});
  EXPECT_EQ(c.header_line, 2);
  EXPECT_EQ(c.header, (Cells{"mach", "note", "cx"}));
  EXPECT_EQ(c.present, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(c.rows(), 2u);
  EXPECT_EQ(c.row_lines, (std::vector<int>{3, 5}));
  EXPECT_EQ(c.At(0, 0), 0.5);
  EXPECT_EQ(c.At(0, 1), 1.0);
  EXPECT_TRUE(std::isnan(c.At(1, 1)));
  EXPECT_TRUE(std::isnan(c.At(0, 2)));
}

TEST(ReadCsvColumnsTest, IssuesNameLineColumnAndText) {
  const std::vector<std::string_view> lines = {"mach,cx", "0.5,abc", "1,2,3"};
  try {
    ReadCsvColumns(lines, "t.csv", "cx", {{"mach"}, {"cx"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t.csv:2: cx column cx = abc: expected a finite number"), std::string::npos) << what;
    EXPECT_NE(what.find("t.csv:3: cx row = 3 cells: expected 2 cells"), std::string::npos) << what;
  }
}


TEST(ReadCsvRecordTest, AQuotedCellMaySpanLinesAndLinesAreCounted) {
  std::istringstream in("id,status,message\r\n1,ok,\"\"\n2,failed,\"step underflow,\nat t = \"\"1\"\"\"\n3,ok, x \n");
  Cells cells;
  int line = 0;
  ASSERT_TRUE(ReadCsvRecord(in, &cells, &line));
  EXPECT_EQ(cells, (Cells{"id", "status", "message"}));
  ASSERT_TRUE(ReadCsvRecord(in, &cells, &line));
  EXPECT_EQ(cells, (Cells{"1", "ok", ""}));
  ASSERT_TRUE(ReadCsvRecord(in, &cells, &line));
  EXPECT_EQ(cells, (Cells{"2", "failed", "step underflow,\nat t = \"1\""}));
  EXPECT_EQ(line, 4);  // the record's line break inside the quotes counted
  ASSERT_TRUE(ReadCsvRecord(in, &cells, &line));
  EXPECT_EQ(cells, (Cells{"3", "ok", "x"}));  // blanks around a cell dropped, as SplitCsvLine
  EXPECT_FALSE(ReadCsvRecord(in, &cells, &line));
  EXPECT_EQ(line, 5);
}

}  // namespace
}  // namespace sixdof
