// University of Wyoming TEXT:LIST soundings (weather_files.h has the format as read): the
// column titles, their units, the dashes, then fixed 7-character fields per level.

#include <cctype>
#include <cmath>
#include <utility>

#include "problem/sounding_levels.h"
#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/input_file.h"

namespace sixdof::internal {
namespace {

constexpr std::size_t kFieldWidth = 7;
constexpr std::size_t kMaxIssues = 20;
constexpr double kKnotMps = 1852.0 / 3600.0;

/// The titles read, their units and quantities (DWPT before RELH: the humidity used).
struct Title {
  std::string_view name;
  std::string_view unit;
  SoundingColumn column;
};
constexpr Title kTitles[] = {
    {"PRES", "hPa", kPressureColumn},   {"HGHT", "m", kHeightColumn},
    {"TEMP", "C", kTemperatureColumn},  {"DWPT", "C", kHumidityColumn},
    {"RELH", "%", kHumidityColumn},     {"DRCT", "deg", kWindDirectionColumn},
    {"SKNT", "knot", kWindSpeedColumn}};
constexpr std::size_t kTitleCount = sizeof(kTitles) / sizeof(kTitles[0]);

struct Word {
  std::string_view text;
  std::size_t end = 0;  ///< 0-based column after its last character
};

std::vector<Word> Words(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back({line.substr(start, i - start), i});
  }
  return words;
}

/// After blanks, a letter or '<': the end of the table (</PRE>, "Station information").
bool EndsTable(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) return false;
  return line[first] == '<' || std::isalpha(static_cast<unsigned char>(line[first]));
}

class WyomingReader {
 public:
  WyomingReader(const std::vector<std::string_view>& lines, const std::string& file)
      : lines_(lines), file_(file) {}

  RawSounding Run() {
    std::size_t header = 0;
    while (header < lines_.size() && !IsWyomingHeader(lines_[header])) ++header;
    if (header == lines_.size()) {
      throw InputError(InputIssue{file_, "", 0, "",
                                  "a University of Wyoming TEXT:LIST sounding: a line of column "
                                  "titles starting PRES HGHT (the file has none)"});
    }
    ReadTitles(header);
    ThrowIfIssues();
    std::size_t next = ReadRows(header + 3);
    ThrowIfIssues();
    for (; next < lines_.size(); ++next) {
      if (!IsWyomingHeader(lines_[next])) continue;
      throw InputError(InputIssue{file_, "", static_cast<int>(next) + 1, "",
                                  "one sounding per file (another begins on this line; the "
                                  "first ended on line " + std::to_string(end_line_) + ")"});
    }
    return std::move(raw_);
  }

 private:
  void Issue(int line, std::string key, std::string value, std::string expected) {
    if (issues_.size() < kMaxIssues) {
      issues_.push_back({file_, std::move(key), line, std::move(value), std::move(expected)});
    }
  }
  void ThrowIfIssues() {
    if (!issues_.empty()) throw InputError(std::move(issues_));
  }
  static std::string Key(std::string_view title) { return "sounding column " + std::string(title); }

  /// The titles' fields, their units on the next line and the dashes on the one after.
  void ReadTitles(std::size_t header) {
    const int line = static_cast<int>(header) + 1;
    const std::vector<Word> titles = Words(lines_[header]);
    const std::vector<Word> units =
        header + 1 < lines_.size() ? Words(lines_[header + 1]) : std::vector<Word>();
    if (units.size() != titles.size()) {
      Issue(line + 1, "sounding units", std::to_string(units.size()) + " units",
            "a line of units below the titles, one per title (" + std::to_string(titles.size()) +
                ")");
    }
    for (std::size_t j = 0; j < titles.size(); ++j) {
      std::size_t t = 0;
      while (t < kTitleCount && kTitles[t].name != titles[j].text) ++t;
      if (t == kTitleCount) continue;  // a column not used (MIXR, THTA, ...)
      if (titles[j].end % kFieldWidth != 0) {
        Issue(line, Key(titles[j].text), std::string(titles[j].text),
              "a title right-aligned in its 7-character field (ending in column " +
                  std::to_string((titles[j].end / kFieldWidth + 1) * kFieldWidth) + ")");
        continue;
      }
      if (field_[t] >= 0) Issue(line, Key(titles[j].text), std::string(titles[j].text), "each title once");
      field_[t] = static_cast<int>(titles[j].end / kFieldWidth) - 1;
      if (units.size() == titles.size() && units[j].text != kTitles[t].unit) {
        Issue(line + 1, Key(titles[j].text), std::string(units[j].text),
              "the unit " + std::string(kTitles[t].unit) + " (TEXT:LIST's)");
      }
    }
    for (std::size_t t = 0; t < 3; ++t) {
      if (field_[t] < 0) Issue(line, Key(kTitles[t].name), "", "a column " + std::string(kTitles[t].name));
    }
    const std::string_view dashes = header + 2 < lines_.size() ? lines_[header + 2] : "";
    if (dashes.find_first_not_of(" -") != std::string_view::npos || dashes.find('-') == std::string_view::npos) {
      Issue(line + 2, "sounding", "", "a line of dashes below the units");
    }
    Columns();
  }

  /// The quantities' titles: the first of DWPT, RELH the table has is the humidity.
  void Columns() {
    raw_.file = file_;
    for (std::size_t t = 0; t < kTitleCount; ++t) {
      if (field_[t] < 0 || source_[kTitles[t].column] >= 0) continue;
      source_[kTitles[t].column] = static_cast<int>(t);
      raw_.keys[kTitles[t].column] = Key(kTitles[t].name);
    }
    raw_.pressure_to_pa = 100.0;
    raw_.temperature_to_k = 273.15;
    raw_.dew_point_to_k = 273.15;
    const int humidity = source_[kHumidityColumn];
    if (humidity >= 0) raw_.humidity = kTitles[humidity].name == "DWPT" ? Humidity::kDewPoint : Humidity::kRelative;
    raw_.wind_speed_to_mps = kKnotMps;
  }

  /// The field of title t on a line: NaN when blank.
  double Field(std::string_view text, int line, std::size_t t) {
    const std::size_t first = static_cast<std::size_t>(field_[t]) * kFieldWidth;
    const std::string_view cell = first < text.size() ? text.substr(first, kFieldWidth) : "";
    const std::size_t a = cell.find_first_not_of(" \t");
    if (a == std::string_view::npos) return std::nan("");
    const std::string_view number = cell.substr(a, cell.find_last_not_of(" \t") - a + 1);
    double v = 0.0;
    if (ParseFiniteNumber(number, &v)) return v;
    Issue(line, Key(kTitles[t].name), std::string(number),
          "a number, or blanks (missing), in columns " + std::to_string(first + 1) + "-" +
              std::to_string(first + kFieldWidth) + " (the 7-character field of " +
              std::string(kTitles[t].name) + ")");
    return std::nan("");
  }

  /// The levels from `first` to the end of the table; returns the line after it.
  std::size_t ReadRows(std::size_t first) {
    const std::size_t limit = CurrentInputPolicy().max_table_points;
    std::size_t i = first;
    for (; i < lines_.size() && !EndsTable(lines_[i]); ++i) {
      if (lines_[i].find_first_not_of(" \t") == std::string_view::npos) continue;
      const int line = static_cast<int>(i) + 1;
      std::array<double, kSoundingColumnCount> level;
      level.fill(std::nan(""));
      for (int c = 0; c < kSoundingColumnCount; ++c) {
        if (source_[c] >= 0) level[c] = Field(lines_[i], line, static_cast<std::size_t>(source_[c]));
      }
      // A level without pressure, height or temperature (below the ground, not observed).
      if (std::isnan(level[kPressureColumn]) || std::isnan(level[kHeightColumn]) ||
          std::isnan(level[kTemperatureColumn])) {
        continue;
      }
      if (raw_.levels.size() == limit) {
        throw InputError(InputIssue{file_, "sounding", line, "",
                                    "a sounding of at most " + std::to_string(limit) +
                                        " levels (--max-table-points raises the limit)"});
      }
      raw_.levels.push_back(level);
      raw_.lines.push_back(line);
    }
    end_line_ = static_cast<int>(i);
    return i;
  }

  const std::vector<std::string_view>& lines_;
  std::string file_;
  int field_[kTitleCount] = {-1, -1, -1, -1, -1, -1, -1};
  std::array<int, kSoundingColumnCount> source_ = {-1, -1, -1, -1, -1, -1};  ///< title per quantity
  RawSounding raw_;
  std::vector<InputIssue> issues_;
  int end_line_ = 0;
};

}  // namespace

bool IsWyomingHeader(std::string_view line) {
  const std::vector<Word> words = Words(line);
  return words.size() >= 2 && words[0].text == "PRES" && words[1].text == "HGHT";
}

RawSounding ParseWyomingSounding(const std::vector<std::string_view>& lines,
                                 const std::string& file) {
  return WyomingReader(lines, file).Run();
}

}  // namespace sixdof::internal
