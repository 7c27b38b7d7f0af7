// Weather input files (problem/weather_files.h): the shipped University of Wyoming TEXT:LIST
// example, CSV soundings in every unit the columns allow, wind table CSV files, and every kind
// of bad input with the file, line, column, value and expectation in its message.

#include "sixdof/problem/weather_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/environment/sounding.h"
#include "sixdof/input/input_file.h"
#include "support/input_messages.h"
#include "support/reference.h"
#include "support/temp_dir.h"

namespace sixdof {
namespace {

using testing::Contains;
using testing::FormatIssues;
using testing::IssuesOf;

constexpr double kKnot = 1852.0 / 3600.0;

/// Every issue of parsing `text` as a sounding, formatted.
std::string SoundingErrors(const std::string& text, const std::string& format = "") {
  return FormatIssues(IssuesOf([&] { ParseSounding(text, "s.txt", format); }));
}

TEST(WeatherFilesTest, ReadsTheShippedWyomingExample) {
  const auto file = testing::SourceDir() / "problems/weather/synthetic_sounding.txt";
  const SoundingSpec s = ReadSoundingFile(file, "synthetic_sounding.txt");
  EXPECT_EQ(s.format, "wyoming");
  // 31 rows; the 1000 hPa row below the ground (no temperature) is skipped.
  ASSERT_EQ(s.geopotential_height_m.size(), 30u);
  EXPECT_EQ(s.geopotential_height_m.front(), 10.0);
  EXPECT_DOUBLE_EQ(s.pressure_pa.front(), 99640.0);
  EXPECT_DOUBLE_EQ(s.temperature_k.front(), 288.95);
  // DWPT 13.6 C: e = 611.2 exp(17.67 * 13.6 / 257.1) = 1556.39 Pa.
  EXPECT_NEAR(s.vapour_pressure_pa.front(), 1556.3936921575332, 1e-9);
  EXPECT_EQ(s.geopotential_height_m.back(), 31201.0);
  EXPECT_DOUBLE_EQ(s.pressure_pa.back(), 1000.0);
  EXPECT_EQ(s.vapour_pressure_pa.back(), 0.0);  // no humidity above 100 hPa: dry
  // One level (12600 m') has no wind.
  ASSERT_EQ(s.wind_speed_mps.size(), 29u);
  EXPECT_DOUBLE_EQ(s.wind_speed_mps.front(), 8.0 * kKnot);
  EXPECT_EQ(s.wind_direction_deg.front(), 320.0);
  EXPECT_EQ(s.wind_geopotential_height_m[17], 13500.0);
  EXPECT_DOUBLE_EQ(s.wind_speed_mps[17], 46.0 * kKnot);
}

TEST(WeatherFilesTest, CsvInEveryUnit) {
  const std::string si =
      "# a sounding\ngeopotential_height_m,pressure_pa,temperature_k,dewpoint_k,wind_speed_mps,"
      "wind_direction_deg\n0,101325,288.15,283.15,5,270\n1000,89876,281.65,,,\n"
      "2000,79501,275.15,260,12.5,265\n";
  const SoundingSpec a = ParseSounding(si, "a.csv");
  EXPECT_EQ(a.format, "csv");
  ASSERT_EQ(a.geopotential_height_m.size(), 3u);
  EXPECT_NEAR(a.vapour_pressure_pa[0], SaturationVapourPressurePa(283.15), 1e-12);
  EXPECT_EQ(a.vapour_pressure_pa[1], 0.0);  // blank: dry
  ASSERT_EQ(a.wind_speed_mps.size(), 2u);    // blank: no wind at 1000 m'
  EXPECT_EQ(a.wind_geopotential_height_m[1], 2000.0);
  // The same in hPa and C, geometric heights, relative humidity.
  const std::string other =
      "height_m,pressure_hpa,temperature_c,relative_humidity_pct,note\n"
      "0,1013.25,15,50,ground\n1000.157,898.76,8.5,40.5,\"a, quoted\"\n";
  const SoundingSpec b = ParseSounding(other, "b.csv");
  EXPECT_NEAR(b.geopotential_height_m[1], GeopotentialFromGeometricM(1000.157), 1e-9);
  EXPECT_DOUBLE_EQ(b.pressure_pa[1], 89876.0);
  EXPECT_DOUBLE_EQ(b.temperature_k[1], 281.65);
  EXPECT_NEAR(b.vapour_pressure_pa[0], 0.5 * SaturationVapourPressurePa(288.15), 1e-12);
  EXPECT_TRUE(b.wind_speed_mps.empty());
  // A dew point in C with a temperature in K.
  const SoundingSpec c = ParseSounding(
      "geopotential_height_m,pressure_pa,temperature_k,dewpoint_c\n0,1e5,290,10\n100,9.9e4,289,9\n",
      "c.csv");
  EXPECT_NEAR(c.vapour_pressure_pa[0], SaturationVapourPressurePa(283.15), 1e-12);
}

TEST(WeatherFilesTest, BadCsvLevelsNameLineColumnAndValue) {
  const std::string header = "geopotential_height_m,pressure_hpa,temperature_c,relative_humidity_pct\n";
  // Cells that are not numbers first (the file's cells), then the humidity.
  EXPECT_TRUE(Contains(SoundingErrors(header + "0,1000,15,50\n2000,800,x,20\n"),
                       "s.txt:3: sounding column temperature_c = x: expected a finite number"));
  const std::string errors =
      SoundingErrors(header + "0,1000,15,50\n500,1010,12,40\n500,900,10,101\n1500,-5,-300,-1\n");
  EXPECT_TRUE(Contains(errors, "s.txt:4: sounding column relative_humidity_pct = 101: expected a "
                               "relative humidity from 0 to 100 %"));
  EXPECT_TRUE(Contains(errors, "s.txt:5: sounding column relative_humidity_pct = -1: expected"));
  // The level checks come once the cells read: heights, pressures, temperatures.
  const std::string levels =
      SoundingErrors(header + "0,1000,15,50\n500,1010,12,40\n500,900,10,10\n1500,-5,-300,1\n");
  EXPECT_TRUE(Contains(levels, "s.txt:3: sounding column pressure_hpa = 1010: expected a pressure "
                               "below the level before's (pressure falls with height) (line 2: 1000)"));
  EXPECT_TRUE(Contains(levels, "s.txt:4: sounding column geopotential_height_m = 500: expected a "
                               "height above the level before (line 3: 500)"));
  EXPECT_TRUE(Contains(levels, "s.txt:5: sounding column pressure_hpa = -5: expected a pressure > 0"));
  EXPECT_TRUE(Contains(levels, "s.txt:5: sounding column temperature_c = -300: expected a "
                               "temperature above absolute zero (> 0 K)"));
  EXPECT_TRUE(Contains(SoundingErrors("height_m,pressure_pa,temperature_k,dewpoint_k\n0,1e5,280,281\n"
                                      "10,9e4,280,250\n"),
                       "s.txt:2: sounding column dewpoint_k = 281: expected a dew point at most "
                       "the temperature (280 on this line)"));
  EXPECT_TRUE(Contains(SoundingErrors(header + "0,1000,15,50\n"),
                       "s.txt:2: sounding = 1 level: expected at least 2 levels"));
  EXPECT_TRUE(Contains(SoundingErrors("height_m,pressure_pa,temperature_k,wind_speed_mps,"
                                      "wind_direction_deg\n0,1e5,280,-3,10\n10,9e4,280,3,400\n"),
                       "s.txt:2: sounding column wind_speed_mps = -3: expected a wind speed >= 0"));
}

TEST(WeatherFilesTest, BadCsvColumnsAreNamed) {
  EXPECT_TRUE(Contains(SoundingErrors("pressure_pa,temperature_k\n1e5,280\n"),
                       "s.txt:1: sounding (missing): expected a column geopotential_height_m or "
                       "height_m in the header (columns: pressure_pa, temperature_k)"));
  EXPECT_TRUE(Contains(SoundingErrors("height_m,pressure_pa,pressure_hpa,temperature_k\n"),
                       "s.txt:1: sounding column pressure_hpa = pressure_hpa: expected one column "
                       "of pressure_pa or pressure_hpa; the header also has pressure_pa"));
  EXPECT_TRUE(Contains(SoundingErrors("height_m,pressure_pa,temperature_k,wind_speed_mps\n"),
                       "sounding column wind_direction_deg (missing): expected both wind_speed_mps "
                       "and wind_direction_deg, or neither"));
  EXPECT_TRUE(Contains(SoundingErrors("height_m,pressure_pa,temperature_k\n0,1e5\n"),
                       "s.txt:2: sounding row = 2 cells: expected 3 cells"));
  EXPECT_TRUE(Contains(SoundingErrors("# nothing\n"), "s.txt: sounding (missing): expected a header line"));
}

/// The shipped example's text, with the first `from` replaced by `to`.
std::string Example(const std::string& from = "", const std::string& to = "") {
  std::ifstream in(testing::SourceDir() / "problems/weather/synthetic_sounding.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return from.empty() ? text : testing::ReplaceFirst(text, from, to);
}

TEST(WeatherFilesTest, BadWyomingTextNamesLineAndField) {
  const std::string row = "  945.8    450   11.9   10.8     93   8.62    315     12";
  EXPECT_TRUE(Contains(SoundingErrors(Example(row, "  945.8    450   1x.9   10.8")),
                       "s.txt:13: sounding column TEMP = 1x.9: expected a number, or blanks "
                       "(missing), in columns 15-21 (the 7-character field of TEMP)"));
  EXPECT_TRUE(Contains(SoundingErrors(Example(row, "  945.8  -1000   11.9   10.8")),
                       "s.txt:13: sounding column HGHT = -1000: expected a height above the "
                       "level before (line 12: 10)"));
  EXPECT_TRUE(Contains(SoundingErrors(Example(row, "  998.8    450   11.9   10.8")),
                       "s.txt:13: sounding column PRES = 998.8: expected a pressure below the "
                       "level before's (pressure falls with height) (line 12: 996.4)"));
  EXPECT_TRUE(Contains(SoundingErrors(Example(row, "  945.8    450   11.9   12.8")),
                       "s.txt:13: sounding column DWPT = 12.8: expected a dew point at most the "
                       "temperature (11.9 on this line)"));
  EXPECT_TRUE(Contains(SoundingErrors(Example("   PRES   HGHT   TEMP", "   PRES   HGHT  TEMP ")),
                       "s.txt:8: sounding column TEMP = TEMP: expected a title right-aligned"));
  EXPECT_TRUE(Contains(SoundingErrors(Example("    hPa     m      C", "    hPa    ft      C")),
                       "s.txt:9: sounding column HGHT = ft: expected the unit m"));
  EXPECT_TRUE(Contains(SoundingErrors(Example("</PRE><H3>", "   PRES   HGHT   TEMP\n</PRE><H3>")),
                       "expected one sounding per file"));
  EXPECT_TRUE(Contains(SoundingErrors("PRES HGHT\n", "wyoming"), "s.txt:2: sounding units"));
  EXPECT_TRUE(Contains(SoundingErrors("no table here\n", "wyoming"),
                       "s.txt: expected a University of Wyoming TEXT:LIST sounding"));
}

/// Sets input policy limits for one test and restores the policy after it.
class PolicyLimits {
 public:
  PolicyLimits(std::uintmax_t max_table_points, std::uintmax_t max_file_bytes)
      : saved_(CurrentInputPolicy()) {
    InputPolicy p = saved_;
    p.max_table_points = max_table_points;
    p.max_file_bytes = max_file_bytes;
    SetInputPolicy(p);
  }
  ~PolicyLimits() { SetInputPolicy(saved_); }

 private:
  InputPolicy saved_;
};

TEST(WeatherFilesTest, SizeLimitsAreThePolicys) {
  std::string csv = "geopotential_height_m,pressure_pa,temperature_k\n";
  for (int i = 0; i < 7; ++i) csv += std::to_string(100 * i) + "," + std::to_string(100000 - 1000 * i) + ",280\n";
  {
    const PolicyLimits limits(5, CurrentInputPolicy().max_file_bytes);
    EXPECT_TRUE(Contains(SoundingErrors(csv), "s.txt:7: sounding (missing): expected a file of at "
                                              "most 5 data rows (--max-table-points raises the limit)"));
    EXPECT_TRUE(Contains(SoundingErrors(Example()), "s.txt:17: sounding (missing): expected a "
                                                    "sounding of at most 5 levels"));
  }
  testing::TempDir dir("weather_files");
  const auto big = dir.Write("big.csv", csv + std::string(200, '#'));
  const PolicyLimits limits(CurrentInputPolicy().max_table_points, 100);
  EXPECT_TRUE(Contains(FormatIssues(IssuesOf([&] { ReadSoundingFile(big, "big.csv"); })),
                       "of at most 100 bytes"));
}

TEST(WeatherFilesTest, WindTableCsv) {
  testing::TempDir dir("weather_files");
  const WindSpec w = ReadWindTableFile(
      dir.Write("w.csv", "altitude_m,north_mps,east_mps\n0,1,2\n1000,3,4\n"), "w.csv");
  EXPECT_EQ(w.altitude_m, (std::vector<double>{0.0, 1000.0}));
  EXPECT_EQ(w.east_mps_table, (std::vector<double>{2.0, 4.0}));
  EXPECT_TRUE(w.speed_mps_table.empty());
  const auto errors = [&](const std::string& text) {
    return FormatIssues(IssuesOf([&] { ReadWindTableFile(dir.Write("bad.csv", text), "bad.csv"); }));
  };
  EXPECT_TRUE(Contains(errors("altitude_m,speed_mps,from_azimuth_deg\n0,1,2\n0,-3,4\n"),
                       "bad.csv:3: wind column altitude_m = 0: expected an altitude above the "
                       "row before's (line 2: 0)"));
  EXPECT_TRUE(Contains(errors("altitude_m,speed_mps,from_azimuth_deg\n0,1,2\n10,-3,4\n"),
                       "bad.csv:3: wind column speed_mps = -3: expected a wind speed >= 0"));
  EXPECT_TRUE(Contains(errors("altitude_m,speed_mps,east_mps\n0,1,2\n"),
                       "bad.csv:1: wind column (missing): expected exactly one pair of columns"));
  EXPECT_TRUE(Contains(errors("altitude_m,north_mps,east_mps\n0,1,2\n"),
                       "bad.csv:1: wind = 1 row: expected at least 2 rows"));
  EXPECT_TRUE(Contains(errors("north_mps,east_mps\n0,1\n"),
                       "bad.csv:1: wind column altitude_m (missing): expected a column named "
                       "'altitude_m'"));
}

}  // namespace
}  // namespace sixdof
