// Sounding files (weather_files.h): the format chosen, a CSV sounding's columns read
// (input/csv_columns.h), then the levels converted and checked (sounding_levels.h).

#include <array>
#include <cmath>
#include <utility>

#include "problem/sounding_levels.h"
#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"
#include "sixdof/problem/weather_files.h"

namespace sixdof {
namespace {

using namespace internal;

/// The CSV columns a sounding may have: alternatives for the same quantity side by side.
enum Request {
  kGeopotentialHeightM,
  kHeightM,
  kPressurePa,
  kPressureHpa,
  kTemperatureK,
  kTemperatureC,
  kDewpointK,
  kDewpointC,
  kRelativeHumidityPct,
  kWindSpeedMps,
  kWindDirectionDeg,
  kRequestCount,
};

const std::vector<CsvColumnRequest>& Requests() {
  static const std::vector<CsvColumnRequest> requests = {
      {"geopotential_height_m", false}, {"height_m", false},
      {"pressure_pa", false},           {"pressure_hpa", false},
      {"temperature_k", false},         {"temperature_c", false},
      {"dewpoint_k", false, true},      {"dewpoint_c", false, true},
      {"relative_humidity_pct", false, true},
      {"wind_speed_mps", false, true},  {"wind_direction_deg", false, true}};
  return requests;
}

/// Which of the alternatives [first, last] the header has; an issue unless exactly one (or,
/// `optional`, at most one).
int Choose(const CsvColumns& csv, int first, int last, bool optional, const std::string& file,
           std::vector<InputIssue>& issues) {
  int chosen = -1;
  std::string names;
  for (int r = first; r <= last; ++r) {
    names += (r > first ? (r == last ? " or " : ", ") : "") + Requests()[r].name;
    if (!csv.present[r]) continue;
    if (chosen >= 0) {
      issues.push_back({file, "sounding column " + Requests()[r].name, csv.header_line,
                        Requests()[r].name,
                        "one column of " + names + "; the header also has " +
                            Requests()[chosen].name});
    }
    chosen = r;
  }
  if (chosen < 0 && !optional) {
    issues.push_back({file, "sounding", csv.header_line, "",
                      "a column " + names + " in the header (" + DescribeCsvHeader(csv.header) + ")"});
  }
  return chosen;
}

RawSounding ParseCsvSounding(const std::vector<std::string_view>& lines, const std::string& file) {
  const CsvColumns csv = ReadCsvColumns(lines, file, "sounding", Requests(),
                                        CurrentInputPolicy().max_table_points);
  std::vector<InputIssue> issues;
  const int height = Choose(csv, kGeopotentialHeightM, kHeightM, false, file, issues);
  const int pressure = Choose(csv, kPressurePa, kPressureHpa, false, file, issues);
  const int temperature = Choose(csv, kTemperatureK, kTemperatureC, false, file, issues);
  const int humidity = Choose(csv, kDewpointK, kRelativeHumidityPct, true, file, issues);
  if (csv.present[kWindSpeedMps] != csv.present[kWindDirectionDeg]) {
    const int missing = csv.present[kWindSpeedMps] ? kWindDirectionDeg : kWindSpeedMps;
    issues.push_back({file, "sounding column " + Requests()[missing].name, csv.header_line, "",
                      "both wind_speed_mps and wind_direction_deg, or neither (the header has " +
                          Requests()[kWindSpeedMps + kWindDirectionDeg - missing].name + ")"});
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  RawSounding raw;
  raw.file = file;
  const std::array<int, kSoundingColumnCount> column = {
      height, pressure, temperature, humidity,
      csv.present[kWindSpeedMps] ? int{kWindSpeedMps} : -1,
      csv.present[kWindDirectionDeg] ? int{kWindDirectionDeg} : -1};
  for (int c = 0; c < kSoundingColumnCount; ++c) {
    if (column[c] >= 0) raw.keys[c] = "sounding column " + Requests()[column[c]].name;
  }
  raw.geometric_height = height == kHeightM;
  raw.pressure_to_pa = pressure == kPressureHpa ? 100.0 : 1.0;
  raw.temperature_to_k = temperature == kTemperatureC ? 273.15 : 0.0;
  raw.dew_point_to_k = humidity == kDewpointC ? 273.15 : 0.0;
  if (humidity >= 0) raw.humidity = humidity == kRelativeHumidityPct ? Humidity::kRelative : Humidity::kDewPoint;
  raw.lines = csv.row_lines;
  for (std::size_t row = 0; row < csv.rows(); ++row) {
    std::array<double, kSoundingColumnCount> level{};
    for (int c = 0; c < kSoundingColumnCount; ++c) {
      level[c] = column[c] >= 0 ? csv.At(row, column[c]) : std::nan("");
    }
    raw.levels.push_back(level);
  }
  return raw;
}

}  // namespace

SoundingSpec ParseSounding(std::string_view text, const std::string& display_name,
                           const std::string& format) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // a UTF-8 byte order mark
  const std::vector<std::string_view> lines = SplitLines(text);
  bool wyoming = format == "wyoming";
  if (format.empty()) {
    for (std::string_view line : lines) wyoming = wyoming || IsWyomingHeader(line);
  }
  SoundingSpec s = FinishRawSounding(wyoming ? ParseWyomingSounding(lines, display_name)
                                             : ParseCsvSounding(lines, display_name));
  s.format = wyoming ? "wyoming" : "csv";
  return s;
}

SoundingSpec ReadSoundingFile(const std::filesystem::path& file, const std::string& display_name,
                              const std::string& format) {
  return ParseSounding(ReadInputFile(file, "sounding file"), display_name, format);
}

}  // namespace sixdof
