#include "sixdof/identification/measurements.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"
#include "sixdof/core/format_number.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/simulation/output_row.h"

namespace sixdof {
namespace {

constexpr std::string_view kSigmaSuffix = "_sigma";
constexpr std::size_t kMaxIssues = 20;  // enough to fix a file, not a flood

bool IsMissing(std::string_view cell) { return cell.empty() || cell == "NA"; }

/// The number a cell holds (csv_columns.h's rule), or nullopt when it is not one finite number.
std::optional<double> ParseNumber(std::string_view cell) {
  double value = 0.0;
  if (!ParseFiniteNumber(cell, &value)) return std::nullopt;
  return value;
}

/// Collects issues of one file and throws them together.
class IssueList {
 public:
  explicit IssueList(std::string file) : file_(std::move(file)) {}
  void Add(int line, std::string key, std::string value, std::string expected) {
    if (issues_.size() < kMaxIssues) {
      issues_.push_back({file_, std::move(key), line, std::move(value), std::move(expected)});
    }
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  /// No further issue is shown (only counted): a message need not be composed.
  bool full() const { return issues_.size() >= kMaxIssues; }
  void ThrowIfAny() {
    if (count_ == 0) return;
    if (count_ > issues_.size()) {
      std::string more = std::to_string(count_ - issues_.size());
      more.insert(0, "(");
      more.append(" more issues not shown)");
      issues_.push_back({file_, "", 0, "", std::move(more)});
    }
    throw InputError(std::move(issues_));
  }

 private:
  std::string file_;
  std::vector<InputIssue> issues_;
  std::size_t count_ = 0;
};

std::string ColumnKey(std::string_view name, std::size_t column) {
  return "column " + std::to_string(column) + " (" + std::string(name) + ")";
}

}  // namespace

std::size_t MeasurementSet::CountObservations() const {
  std::size_t n = 0;
  for (const MeasuredColumn& c : columns) {
    for (double v : c.values) n += std::isnan(v) ? 0 : 1;
  }
  return n;
}

const MeasuredColumn* MeasurementSet::Find(std::string_view name) const {
  for (const MeasuredColumn& c : columns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool IsObservableColumn(std::string_view name) {
  return name != "time_s" && name != "step_s" && FindOutputColumn(name) >= 0;
}

std::vector<std::string_view> ObservableColumnNames() {
  std::vector<std::string_view> names;
  for (std::string_view name : OutputColumnNames()) {
    if (IsObservableColumn(name)) names.push_back(name);
  }
  return names;
}

bool IsAngleColumn(std::string_view name) { return name.ends_with("_deg"); }

MeasurementSet ReadMeasurements(const std::filesystem::path& file) {
  return ParseMeasurements(ReadInputFile(file, "measurement file (CSV)"), file.string());
}

namespace {

/// Header and data lines (not blank, not a # comment), with their line numbers.
std::vector<std::pair<int, std::string_view>> DataLines(std::string_view text) {
  std::vector<std::pair<int, std::string_view>> lines;
  const std::vector<std::string_view> all = SplitLines(text);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!IsCsvSkippedLine(all[i])) lines.emplace_back(static_cast<int>(i) + 1, all[i]);
  }
  return lines;
}

/// What each header column is: time, an observable (its index in m.columns), or its sigma.
struct HeaderLayout {
  std::vector<std::string> names;
  int time_column = -1;
  std::vector<int> role;       ///< index into m.columns, or -1 for time
  std::vector<bool> is_sigma;
};

/// The sigma columns, once every observable is known.
void ReadSigmaColumns(int header_line, const std::map<std::string, std::size_t, std::less<>>& seen,
                      MeasurementSet* m, HeaderLayout* h, IssueList* issues) {
  for (std::size_t j = 0; j < h->names.size(); ++j) {
    const std::string_view name = h->names[j];
    if (!name.ends_with(kSigmaSuffix) || seen.find(name)->second != j + 1) continue;
    const std::string_view base = name.substr(0, name.size() - kSigmaSuffix.size());
    if (!IsObservableColumn(base)) continue;
    bool found = false;
    for (std::size_t c = 0; c < m->columns.size(); ++c) {
      if (m->columns[c].name == base) {
        h->role[j] = static_cast<int>(c);
        h->is_sigma[j] = true;
        found = true;
      }
    }
    if (!found) {
      issues->Add(header_line, ColumnKey(name, j + 1), std::string(name),
                  "a sigma column of an observable that the file has (no column " +
                      std::string(base) + ")");
    }
  }
}

/// Header: time_s, observables, <observable>_sigma.
HeaderLayout ReadHeader(int header_line, std::string_view header_text, MeasurementSet* m,
                        IssueList* issues) {
  HeaderLayout h;
  h.names = SplitCsvLine(header_text);
  h.role.assign(h.names.size(), -1);
  h.is_sigma.assign(h.names.size(), false);
  std::map<std::string, std::size_t, std::less<>> seen;
  const std::vector<std::string_view> observables = ObservableColumnNames();
  for (std::size_t j = 0; j < h.names.size(); ++j) {
    const std::string_view name = h.names[j];
    if (!seen.emplace(std::string(name), j + 1).second) {
      issues->Add(header_line, ColumnKey(name, j + 1), std::string(name),
                  "each column once (also column " + std::to_string(seen.find(name)->second) + ")");
      continue;
    }
    if (name == "time_s") {
      h.time_column = static_cast<int>(j);
    } else if (IsObservableColumn(name)) {
      h.role[j] = static_cast<int>(m->columns.size());
      m->columns.push_back({std::string(name), FindOutputColumn(name), static_cast<int>(j + 1), {}, {}});
    } else if (!name.ends_with(kSigmaSuffix) || !IsObservableColumn(name.substr(0, name.size() - kSigmaSuffix.size()))) {
      std::string expected = "time_s, a trajectory.csv column other than time_s and step_s, or "
                             "<column>_sigma";
      if (!issues->full()) {  // beyond the shown issues, no suggestion to compute
        if (const auto near = NearestName(name, observables)) {
          expected += "; did you mean " + std::string(*near) + "?";
        }
      }
      issues->Add(header_line, ColumnKey(name, j + 1), std::string(name), expected);
    }
  }
  ReadSigmaColumns(header_line, seen, m, &h, issues);
  if (h.time_column < 0) issues->Add(header_line, "header", std::string(header_text), "a time_s column");
  if (m->columns.empty()) {
    issues->Add(header_line, "header", std::string(header_text),
                "at least one observable column (a trajectory.csv column name)");
  }
  return h;
}

/// One data row into m (its time, then its values and sigmas); issues for bad cells.
void ReadRow(int line, std::string_view row_text, const HeaderLayout& h, MeasurementSet* m,
             IssueList* issues) {
  const std::vector<std::string> cells = SplitCsvLine(row_text);
  if (cells.size() != h.names.size()) {
    issues->Add(line, "row", std::string(row_text),
                std::to_string(h.names.size()) + " comma-separated cells, one per header column (found " +
                    std::to_string(cells.size()) + ")");
    return;
  }
  const std::string_view time_cell = cells[static_cast<std::size_t>(h.time_column)];
  const auto time = ParseNumber(time_cell);
  const auto time_key = [&] { return ColumnKey("time_s", static_cast<std::size_t>(h.time_column) + 1); };
  if (!time) {
    issues->Add(line, time_key(), std::string(time_cell), "a finite number of seconds (time is never missing)");
    return;
  }
  if (!m->time_s.empty() && !(*time > m->time_s.back())) {
    issues->Add(line, time_key(), std::string(time_cell),
                "strictly increasing times: greater than " + FormatNumber(m->time_s.back()) +
                    " on line " + std::to_string(m->lines.back()));
    return;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m->time_s.push_back(*time);
  m->lines.push_back(line);
  for (MeasuredColumn& c : m->columns) c.values.push_back(nan);
  for (std::size_t j = 0; j < h.names.size(); ++j) {
    if (h.role[j] < 0) continue;
    MeasuredColumn& c = m->columns[static_cast<std::size_t>(h.role[j])];
    if (h.is_sigma[j] && c.sigma.size() < m->time_s.size()) c.sigma.resize(m->time_s.size(), nan);
    if (IsMissing(cells[j])) continue;
    const auto value = ParseNumber(cells[j]);
    if (!value || (h.is_sigma[j] && !(*value > 0.0))) {
      issues->Add(line, ColumnKey(h.names[j], j + 1), std::string(cells[j]),
                  h.is_sigma[j] ? "a standard deviation > 0, or an empty cell or NA when not given"
                                : "a finite number, or an empty cell or NA for a missing value");
      continue;
    }
    (h.is_sigma[j] ? c.sigma.back() : c.values.back()) = *value;
  }
}

}  // namespace

MeasurementSet ParseMeasurements(std::string_view text, const std::string& source_name) {
  MeasurementSet m;
  m.source = source_name;
  IssueList issues(source_name);
  const std::vector<std::pair<int, std::string_view>> lines = DataLines(text);
  if (lines.empty()) {
    issues.Add(0, "", "", "a header line starting with time_s, then one row per measurement time");
    issues.ThrowIfAny();
  }
  const auto [header_line, header_text] = lines.front();
  const HeaderLayout header = ReadHeader(header_line, header_text, &m, &issues);
  issues.ThrowIfAny();
  for (std::size_t j = 0; j < header.names.size(); ++j) {
    if (header.is_sigma[j]) m.columns[static_cast<std::size_t>(header.role[j])].sigma.clear();
  }
  for (std::size_t r = 1; r < lines.size(); ++r) ReadRow(lines[r].first, lines[r].second, header, &m, &issues);
  if (issues.empty() && m.CountObservations() == 0) {
    issues.Add(lines.front().first, "", "", "at least one row with a measured value");
  }
  issues.ThrowIfAny();
  return m;
}

std::string FormatMeasurementsCsv(const MeasurementSet& m, const std::vector<std::string>& comment) {
  std::string text;
  for (const std::string& line : comment) text += "# " + line + "\n";
  text += "time_s";
  std::vector<const MeasuredColumn*> sigma_columns;
  for (const MeasuredColumn& c : m.columns) {
    text += ',';
    text += c.name;
    for (double s : c.sigma) {
      if (!std::isnan(s)) {
        sigma_columns.push_back(&c);
        break;
      }
    }
  }
  for (const MeasuredColumn* c : sigma_columns) {
    text += ',';
    text += c->name;
    text += kSigmaSuffix;
  }
  text += '\n';
  const auto cell = [](double v) { return std::isnan(v) ? std::string() : FormatNumber(v); };
  for (std::size_t r = 0; r < m.time_s.size(); ++r) {
    text += FormatNumber(m.time_s[r]);
    for (const MeasuredColumn& c : m.columns) {
      text += ',';
      text += cell(c.values[r]);
    }
    for (const MeasuredColumn* c : sigma_columns) {
      text += ',';
      text += cell(c->sigma[r]);
    }
    text += '\n';
  }
  return text;
}

}  // namespace sixdof
