// Thrust curve files (problem/motor_curve.h): RASP .eng and time_s,thrust_n CSV, and the
// checks of a curve, with the file, line and value of each bad input in the message.

#include "sixdof/problem/motor_curve.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "sixdof/core/error.h"
#include "support/input_messages.h"
#include "support/temp_dir.h"

namespace sixdof {
namespace {

using testing::Contains;

/// This file's temporary folder.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("motor_curve") {}
};

/// The message of the InputError that reading `file` throws ("" when none is thrown).
std::string ReadError(const std::filesystem::path& file, const std::string& display) {
  try {
    ReadThrustCurveFile(file, display);
  } catch (const InputError& e) {
    std::string text;
    for (const InputIssue& issue : e.issues()) text += issue.Format() + "\n";
    return text;
  }
  return "";
}

TEST(ThrustCurveFileTest, ReadsRaspEngWithCommentsAndHeader) {
  TempDir dir;
  const auto file = dir.Write("k.eng",
                              "; AeroTech K400C\n"
                              ";   from a RASP file\n"
                              "\n"
                              "K400C 54 410 P 0.493 1.079 AT\n"
                              "   0.008 376.374\n"
                              "0.025\t526.181   ; peak\r\n"
                              "\n"
                              "3.259 0.0\n"
                              ";\n");
  const ThrustCurveFile read = ReadThrustCurveFileWithHeader(file, "motors/k.eng");
  ASSERT_TRUE(read.header.has_value());
  EXPECT_EQ(read.header->name, "K400C");
  EXPECT_EQ(read.header->diameter_mm, 54.0);
  EXPECT_EQ(read.header->length_mm, 410.0);
  EXPECT_EQ(read.header->delays, "P");
  EXPECT_EQ(read.header->propellant_kg, 0.493);
  EXPECT_EQ(read.header->total_kg, 1.079);
  EXPECT_EQ(read.header->manufacturer, "AT");
  EXPECT_EQ(read.header->line, 4);
  // As written: no (0, 0) point is put before the first one at 0.008 s.
  EXPECT_EQ(read.curve.time_s, (std::vector<double>{0.008, 0.025, 3.259}));
  EXPECT_EQ(read.curve.thrust_n, (std::vector<double>{376.374, 526.181, 0.0}));
  EXPECT_EQ(read.point_lines, (std::vector<int>{5, 6, 8}));
  EXPECT_EQ(ReadThrustCurveFile(file, "k").time_s, read.curve.time_s);
}

TEST(ThrustCurveFileTest, ReadsCsv) {
  TempDir dir;
  const auto file = dir.Write("curve.CSV", "# a comment\ntime_s, thrust_n\n0,0\n0.1,+50\n\n1.5, 2e1\n");
  const ThrustCurveFile read = ReadThrustCurveFileWithHeader(file, "curve.CSV");
  EXPECT_FALSE(read.header.has_value());
  EXPECT_EQ(read.curve.time_s, (std::vector<double>{0.0, 0.1, 1.5}));
  EXPECT_EQ(read.curve.thrust_n, (std::vector<double>{0.0, 50.0, 20.0}));
  EXPECT_EQ(read.point_lines, (std::vector<int>{3, 4, 6}));
}

TEST(ThrustCurveFileTest, BadPointsNameFileLineAndValue) {
  TempDir dir;
  struct Case {
    const char* name;
    std::string text;
    std::string line;       // ":<line>"
    std::string value;
    std::string expected;
  };
  const Case cases[] = {
      {"negative_time.csv", "time_s,thrust_n\n-0.25,10\n1,20\n", ":2", "-0.25", "a first time >= 0 s"},
      {"not_increasing.csv", "time_s,thrust_n\n0,0\n0.5,10\n\n0.5,20\n", ":5", "0.5",
       "a time after the previous point's 0.5 s"},
      {"negative_thrust.eng", "X 29 100 P 0.1 0.2 Y\n0 0\n0.5 -3.5\n1 0\n", ":3", "-3.5", "a thrust >= 0 N"},
      {"nan.eng", "X 29 100 P 0.1 0.2 Y\n0 0\n0.5 nan\n1 0\n", ":3", "nan", "a finite thrust"},
      {"text.eng", "; c\nX 29 100 P 0.1 0.2 Y\n0 0\n0.5 abc\n1 0\n", ":4", "0.5 abc",
       "two numbers: time (s) and thrust (N)"},
      {"extra.eng", "X 29 100 P 0.1 0.2 Y\n0 0\n0.5 10 3\n1 0\n", ":3", "0.5 10 3", "two numbers"},
      {"one.eng", "X 29 100 P 0.1 0.2 Y\n0.5\n1 0\n", ":2", "0.5", "two numbers"},
      {"cells.csv", "time_s,thrust_n\n0,0\n0.5;10\n", ":3", "0.5;10", "two numbers"},
      {"header.csv", "time,thrust\n0,0\n1,5\n", ":1", "time,thrust", "time_s,thrust_n"},
      {"columns.csv", "time_s,thrust_n,mass\n0,0,1\n", ":1", "time_s,thrust_n,mass", "found 3 columns"},
      {"eng_header.eng", "X 29 100 P 0.1\n0 0\n1 5\n", ":1", "X 29 100 P 0.1", "the RASP header"},
      {"one_point.csv", "time_s,thrust_n\n0.5,10\n", ":2", "1 point", "at least 2 points"},
      {"no_impulse.csv", "time_s,thrust_n\n0,0\n1,0\n", ":2", "0 N s", "positive total impulse"},
  };
  for (const Case& c : cases) {
    const auto file = dir.Write(c.name, c.text);
    const std::string message = ReadError(file, std::string("in/") + c.name);
    EXPECT_TRUE(Contains(message, std::string("in/") + c.name + c.line + ":")) << c.name;
    EXPECT_TRUE(Contains(message, c.value)) << c.name;
    EXPECT_TRUE(Contains(message, c.expected)) << c.name;
  }
  // A file's point is named by its column and 1-based index (the third point here).
  EXPECT_TRUE(Contains(ReadError(dir.Path("not_increasing.csv"), "c.csv"), "c.csv:5: time_s[3] = 0.5: expected"));
}

TEST(ThrustCurveFileTest, AWrongHeaderIsEchoedAtMost80Characters) {
  TempDir dir;
  const std::string tail = "SECRET_TAIL_OF_THE_LINE";
  const std::string header = "a," + std::string(100, 'b') + "," + tail;
  const std::string message = ReadError(dir.Write("long.csv", header + "\n0,1\n"), "long.csv");
  EXPECT_TRUE(Contains(message, "long.csv:1:"));
  EXPECT_TRUE(Contains(message, "a," + std::string(78, 'b') + "..."));  // the first 80 bytes
  EXPECT_FALSE(Contains(message, tail));
  EXPECT_FALSE(Contains(message, std::string(79, 'b')));
}

TEST(ThrustCurveFileTest, RefusesOtherFilesAndTooManyPoints) {
  TempDir dir;
  EXPECT_TRUE(Contains(ReadError(dir.Write("curve.txt", "0 0\n1 1\n"), "curve.txt"), "*.eng (RASP) or *.csv"));
  EXPECT_TRUE(Contains(ReadError(dir.Path("missing.eng"), "missing.eng"), "thrust curve file"));
  EXPECT_TRUE(Contains(ReadError(dir.Write("empty.eng", "; only comments\n"), "empty.eng"), "header line"));
  std::string text = "time_s,thrust_n\n";
  for (std::size_t i = 0; i <= kMaxThrustCurvePoints; ++i) text += std::to_string(i) + ",1\n";
  const std::string message = ReadError(dir.Write("many.csv", text), "many.csv");
  // The 100001st point is on line 100002 (the header is line 1).
  EXPECT_TRUE(Contains(message, "many.csv:100002:"));
  EXPECT_TRUE(Contains(message, "at most 100000 points"));
}

TEST(ThrustCurveFileTest, CheckNamesThePointInAnInlineCurve) {
  const ThrustCurve curve{{0.0, 1.0, 0.5}, {0.0, 10.0, -1.0}};
  try {
    CheckThrustCurve(curve, "problem.toml", "vehicle.motors[1]", 12);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u);  // the third point's time and its thrust
    EXPECT_EQ(e.issues()[0].Format(),
              "problem.toml:12: vehicle.motors[1].time_s[3] = 0.5: expected a time after the "
              "previous point's 1 s");
    EXPECT_EQ(e.issues()[1].Format(),
              "problem.toml:12: vehicle.motors[1].thrust_n[3] = -1: expected a thrust >= 0 N");
  }
  EXPECT_NO_THROW(CheckThrustCurve(ThrustCurve{{0.0, 1.0}, {0.0, 10.0}}, "p.toml", "c", 0));
}

}  // namespace
}  // namespace sixdof
