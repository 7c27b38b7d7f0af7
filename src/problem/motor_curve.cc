#include "sixdof/problem/motor_curve.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"

namespace sixdof {
namespace {

constexpr std::size_t kMaxIssues = 20;       ///< issues reported at once
constexpr std::size_t kMaxEchoedChars = 80;  ///< of a line quoted in a message
constexpr const char* kPointExpected = "two numbers: time (s) and thrust (N)";
constexpr const char* kCsvHeader = "time_s,thrust_n";

std::string_view Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

/// At most kMaxEchoedChars bytes of a line for a message, cut before a UTF-8 continuation
/// byte so that no character is split, with "..." when cut.
std::string Echo(std::string_view line) {
  if (line.size() <= kMaxEchoedChars) return std::string(line);
  std::size_t cut = kMaxEchoedChars;
  while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
  return std::string(line.substr(0, cut)) + "...";
}

/// A whole token as a number (C locale, optional leading '+'); "inf" and "nan" parse, so that
/// CheckThrustCurve names them as not finite. Out of range (1e999) does not parse.
bool ParseNumber(std::string_view s, double* out) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty();
}

/// The blank-separated fields of a RASP line (a CSV line is split by SplitCsvLine).
std::vector<std::string> SplitBlanks(std::string_view s) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) fields.emplace_back(s.substr(start, i - start));
  }
  return fields;
}

/// Collects a file's points and its malformed lines.
class PointReader {
 public:
  explicit PointReader(std::string display_name) : display_(std::move(display_name)) {}

  /// One point line `text`, split into `fields`: exactly two numbers.
  void Add(std::string_view text, int line, const std::vector<std::string>& fields) {
    double t = 0.0, f = 0.0;
    if (fields.size() != 2 || !ParseNumber(fields[0], &t) || !ParseNumber(fields[1], &f)) {
      if (issues_.size() < kMaxIssues) issues_.push_back({display_, "", line, Echo(Trim(text)), kPointExpected});
      return;
    }
    if (result_.curve.time_s.size() == kMaxThrustCurvePoints) {
      throw InputError(InputIssue{display_, "", line, "",
                                  "a thrust curve of at most " + std::to_string(kMaxThrustCurvePoints) +
                                      " points (this is point " +
                                      std::to_string(kMaxThrustCurvePoints + 1) + ")"});
    }
    result_.curve.time_s.push_back(t);
    result_.curve.thrust_n.push_back(f);
    result_.point_lines.push_back(line);
  }

  ThrustCurveFile& result() { return result_; }

  /// Throws the malformed lines, if any; else checks the curve and returns it.
  ThrustCurveFile Finish() {
    if (!issues_.empty()) throw InputError(std::move(issues_));
    CheckThrustCurve(result_.curve, display_, "", result_.point_lines);
    return std::move(result_);
  }

 private:
  std::string display_;
  ThrustCurveFile result_;
  std::vector<InputIssue> issues_;
};

EngHeader ParseEngHeader(std::string_view text, int line, const std::string& display) {
  const std::vector<std::string> f = SplitBlanks(text);
  EngHeader h;
  h.line = line;
  bool ok = f.size() == 7;
  if (ok) {
    h.name = f[0];
    h.delays = f[3];
    h.manufacturer = f[6];
    for (auto [field, out] : {std::pair{f[1], &h.diameter_mm}, std::pair{f[2], &h.length_mm},
                              std::pair{f[4], &h.propellant_kg}, std::pair{f[5], &h.total_kg}}) {
      ok = ok && ParseNumber(field, out) && std::isfinite(*out) && *out >= 0.0;
    }
  }
  if (!ok) {
    throw InputError(InputIssue{display, "", line, Echo(Trim(text)),
                                "the RASP header: name diameter_mm length_mm delays propellant_kg "
                                "total_kg manufacturer (7 fields; the 4 sizes and masses numbers >= 0)"});
  }
  return h;
}

/// RASP: ';' comments, blank lines ignored, the header, then the points.
ThrustCurveFile ReadEng(const std::vector<std::string_view>& lines, const std::string& display) {
  PointReader reader(display);
  bool header_read = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view text = Trim(lines[i].substr(0, lines[i].find(';')));
    if (text.empty()) continue;
    const int line = static_cast<int>(i) + 1;
    if (!header_read) {
      reader.result().header = ParseEngHeader(text, line, display);
      header_read = true;
    } else {
      reader.Add(text, line, SplitBlanks(text));
    }
  }
  if (!header_read) {
    throw InputError(InputIssue{display, "", 0, "",
                                "a RASP .eng file: a header line (name diameter_mm length_mm delays "
                                "propellant_kg total_kg manufacturer) and points; the file has none"});
  }
  return reader.Finish();
}

/// CSV: the header time_s,thrust_n, then the points; blank lines and '#' lines ignored.
ThrustCurveFile ReadCsv(const std::vector<std::string_view>& lines, const std::string& display) {
  PointReader reader(display);
  bool header_read = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (IsCsvSkippedLine(lines[i])) continue;
    const std::string_view text = Trim(lines[i]);
    const int line = static_cast<int>(i) + 1;
    const std::vector<std::string> cells = SplitCsvLine(text);
    if (header_read) {
      reader.Add(text, line, cells);
      continue;
    }
    if (cells.size() != 2 || cells[0] != "time_s" || cells[1] != "thrust_n") {
      throw InputError(InputIssue{display, "header", line, Echo(text),
                                  std::string("the header ") + kCsvHeader +
                                      " (two columns, these names, in this order); found " +
                                      std::to_string(cells.size()) + (cells.size() == 1 ? " column" : " columns")});
    }
    header_read = true;
  }
  if (!header_read) {
    throw InputError(InputIssue{display, "", 0, "",
                                std::string("a CSV thrust curve: the header ") + kCsvHeader +
                                    " and one point per row; the file has none"});
  }
  return reader.Finish();
}

/// `<key_path>.time_s[i]` (i from 1), or `time_s[i]` without a key path (a file's point).
std::string PointKey(const std::string& key_path, std::size_t i, const char* field) {
  const std::string name = std::string(field) + "[" + std::to_string(i + 1) + "]";
  return key_path.empty() ? name : key_path + "." + name;
}

}  // namespace

ThrustCurveFile ReadThrustCurveFileWithHeader(const std::filesystem::path& file,
                                              const std::string& display_name) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".eng" && extension != ".csv") {
    throw InputError(InputIssue{display_name, "", 0, file.extension().string(),
                                "a thrust curve file named *.eng (RASP) or *.csv (time_s,thrust_n)"});
  }
  const std::string text = ReadInputFile(file, "thrust curve file");
  std::string_view body(text);
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);  // a UTF-8 byte order mark
  const std::vector<std::string_view> lines = SplitLines(body);
  return extension == ".eng" ? ReadEng(lines, display_name) : ReadCsv(lines, display_name);
}

ThrustCurve ReadThrustCurveFile(const std::filesystem::path& file, const std::string& display_name) {
  return ReadThrustCurveFileWithHeader(file, display_name).curve;
}

void CheckThrustCurve(const ThrustCurve& curve, const std::string& file, const std::string& key_path,
                      const std::vector<int>& point_lines) {
  const std::vector<double>& t = curve.time_s;
  const std::vector<double>& f = curve.thrust_n;
  auto line_of = [&](std::size_t i) { return i < point_lines.size() ? point_lines[i] : 0; };
  const std::string curve_key = key_path.empty() ? "thrust curve" : key_path;
  std::vector<InputIssue> issues;
  if (t.size() != f.size()) {
    throw InputError(InputIssue{file, curve_key, line_of(0), std::to_string(t.size()) + " times",
                                "as many thrusts as times (" + std::to_string(f.size()) + " thrusts)"});
  }
  if (t.size() < 2) {
    throw InputError(InputIssue{file, curve_key, line_of(0),
                                std::to_string(t.size()) + (t.size() == 1 ? " point" : " points"),
                                "at least 2 points (time, thrust)"});
  }
  for (std::size_t i = 0; i < t.size() && issues.size() < kMaxIssues; ++i) {
    const int line = line_of(i);
    if (!std::isfinite(t[i])) {
      issues.push_back({file, PointKey(key_path, i, "time_s"), line, FormatNumber(t[i]), "a finite time (s)"});
    } else if (i == 0 && t[i] < 0.0) {
      issues.push_back({file, PointKey(key_path, i, "time_s"), line, FormatNumber(t[i]),
                        "a first time >= 0 s (the time from ignition)"});
    } else if (i > 0 && std::isfinite(t[i - 1]) && !(t[i] > t[i - 1])) {
      issues.push_back({file, PointKey(key_path, i, "time_s"), line, FormatNumber(t[i]),
                        "a time after the previous point's " + FormatNumber(t[i - 1]) + " s"});
    }
    if (!std::isfinite(f[i])) {
      issues.push_back({file, PointKey(key_path, i, "thrust_n"), line, FormatNumber(f[i]), "a finite thrust (N)"});
    } else if (f[i] < 0.0) {
      issues.push_back({file, PointKey(key_path, i, "thrust_n"), line, FormatNumber(f[i]), "a thrust >= 0 N"});
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  double impulse = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) impulse += 0.5 * (f[i - 1] + f[i]) * (t[i] - t[i - 1]);
  if (!(impulse > 0.0) || !std::isfinite(impulse)) {
    throw InputError(InputIssue{file, curve_key, line_of(0), FormatNumber(impulse) + " N s total impulse",
                                "a finite, positive total impulse (a thrust above 0 N somewhere)"});
  }
}

void CheckThrustCurve(const ThrustCurve& curve, const std::string& file, const std::string& key_path,
                      int first_line_or_0) {
  CheckThrustCurve(curve, file, key_path, std::vector<int>(curve.time_s.size(), first_line_or_0));
}

}  // namespace sixdof
