#include "sixdof/problem/table_io.h"

#include <algorithm>
#include <cctype>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/input/input_file.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/fortran_fields.h"
#include "problem/table_build.h"

namespace sixdof {
namespace {

/// Parses a whole string as a finite double (C locale, optional leading '+').
bool ParsePlainNumber(std::string_view s, double* out) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

// ---------------------------------------------------------------------------------------------
// CSV reader

std::string Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const std::size_t last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

/// Cells of a CSV line: separated by commas outside double quotes, trimmed, quotes removed
/// ("" inside quotes is one quote).
std::vector<std::string> SplitCsv(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(Trim(cell));
  return cells;
}

/// A header cell that can be a column name: letters, digits and '_', at most 64 characters.
bool LooksLikeColumnName(const std::string& cell) {
  return !cell.empty() && cell.size() <= 64 &&
         std::all_of(cell.begin(), cell.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

/// The header's column names for a message. A line that is not a header of names (another
/// kind of file given as a table) is not echoed: messages never show a foreign file's content.
std::string ListColumns(const std::vector<std::string>& header) {
  if (!std::all_of(header.begin(), header.end(), LooksLikeColumnName)) {
    return "the first line is not a header of column names: is this a CSV table?";
  }
  std::string text = "columns: ";
  for (std::size_t i = 0; i < header.size(); ++i) text += (i > 0 ? ", " : "") + header[i];
  return text;
}

constexpr std::size_t kMaxIssues = 20;

}  // namespace

namespace {

/// One data row: the axis values and the value, with its line.
struct CsvRow {
  std::array<double, kMaxTableDimension> x{};
  double value = 0.0;
  int line = 0;
};

/// The header of a table file: its line, its cells, and the columns of the wanted names.
struct CsvHeader {
  std::size_t index = 0;  ///< into the lines
  int line = 0;
  std::vector<std::string> cells;
  std::vector<std::size_t> column;  ///< per wanted name (axes, then the value)
};

CsvHeader ReadHeader(const std::vector<std::string_view>& lines, const std::string& path,
                     const std::string& table_name, const std::vector<std::string>& wanted) {
  CsvHeader h;
  while (h.index < lines.size()) {
    const std::string t = Trim(lines[h.index]);
    if (!t.empty() && t[0] != '#') break;
    ++h.index;
  }
  if (h.index == lines.size()) {
    throw InputError(InputIssue{path, table_name, 0, "",
                                "a header line naming the columns (the file has none)"});
  }
  h.line = static_cast<int>(h.index) + 1;
  h.cells = SplitCsv(lines[h.index]);
  h.column.resize(wanted.size());
  std::vector<InputIssue> issues;
  for (std::size_t w = 0; w < wanted.size(); ++w) {
    const std::string key = table_name + " column " + wanted[w];
    if (std::find(wanted.begin(), wanted.begin() + static_cast<long>(w), wanted[w]) !=
        wanted.begin() + static_cast<long>(w)) {
      issues.push_back({path, key, h.line, wanted[w],
                        "distinct axis and value columns (" + wanted[w] + " is named twice)"});
      continue;
    }
    const auto first = std::find(h.cells.begin(), h.cells.end(), wanted[w]);
    if (first == h.cells.end()) {
      issues.push_back({path, key, h.line, "",
                        "a column named '" + wanted[w] + "' in the header (" + ListColumns(h.cells) + ")"});
    } else if (std::find(first + 1, h.cells.end(), wanted[w]) != h.cells.end()) {
      issues.push_back({path, key, h.line, wanted[w],
                        "a column name given once in the header (" + ListColumns(h.cells) + ")"});
    } else {
      h.column[w] = static_cast<std::size_t>(first - h.cells.begin());
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return h;
}

std::vector<CsvRow> ReadRows(const std::vector<std::string_view>& lines, const CsvHeader& h,
                             const std::string& path, const std::string& table_name,
                             const std::vector<std::string>& wanted, int n_axes) {
  std::vector<CsvRow> rows;
  std::vector<InputIssue> issues;
  for (std::size_t li = h.index + 1; li < lines.size() && issues.size() < kMaxIssues; ++li) {
    const std::string t = Trim(lines[li]);
    if (t.empty() || t[0] == '#') continue;
    const int line = static_cast<int>(li) + 1;
    const std::vector<std::string> cells = SplitCsv(lines[li]);
    if (cells.size() != h.cells.size()) {
      issues.push_back({path, table_name + " row", line, std::to_string(cells.size()) + " cells",
                        std::to_string(h.cells.size()) + " cells, as in the header on line " +
                            std::to_string(h.line)});
      continue;
    }
    CsvRow row;
    row.line = line;
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      const std::string& cell = cells[h.column[w]];
      double v = 0.0;
      if (!ParsePlainNumber(cell, &v)) {
        issues.push_back({path, table_name + " column " + wanted[w], line, cell, "a finite number"});
        continue;
      }
      (w < static_cast<std::size_t>(n_axes) ? row.x[w] : row.value) = v;
    }
    rows.push_back(row);
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return rows;
}

/// The sorted distinct values of each axis column; each needs at least two.
std::vector<std::vector<double>> ReadAxes(const std::vector<CsvRow>& rows, const std::string& path,
                                          const std::string& table_name,
                                          const std::vector<std::string>& axis_columns) {
  const int n_axes = static_cast<int>(axis_columns.size());
  std::vector<std::vector<double>> axes(static_cast<std::size_t>(n_axes));
  std::vector<InputIssue> issues;
  for (int i = 0; i < n_axes; ++i) {
    for (const CsvRow& row : rows) axes[i].push_back(row.x[i]);
    std::sort(axes[i].begin(), axes[i].end());
    axes[i].erase(std::unique(axes[i].begin(), axes[i].end()), axes[i].end());
    if (axes[i].size() < 2) {
      issues.push_back({path, table_name + " column " + axis_columns[i], 0,
                        axes[i].empty() ? "" : FormatNumber(axes[i][0]),
                        "at least 2 distinct values of " + axis_columns[i] + " (axis " +
                            std::to_string(i) + "); found " + std::to_string(axes[i].size()) +
                            " in " + std::to_string(rows.size()) + " rows"});
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return axes;
}

/// The values on the grid of the axes: every grid point exactly once.
std::vector<double> GridValues(const std::vector<CsvRow>& rows, const std::vector<std::vector<double>>& axes,
                               const std::string& path, const std::string& table_name,
                               const std::vector<std::string>& axis_columns) {
  std::size_t total = 1;
  const std::uintmax_t limit = CurrentInputPolicy().max_table_points;
  for (const auto& a : axes) {
    total *= a.size();
    if (total > limit) {  // before the grid is allocated
      throw InputError(InputIssue{path, table_name, 0, "", "a table of at most " + std::to_string(limit) +
                                                               " grid points (the axes' distinct values "
                                                               "span more; --max-table-points raises "
                                                               "the limit)"});
    }
  }
  auto describe = [&](std::size_t index) {
    std::vector<std::size_t> idx(axes.size());
    for (std::size_t i = axes.size(); i-- > 0;) {
      idx[i] = index % axes[i].size();
      index /= axes[i].size();
    }
    std::string text;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      text += (i > 0 ? ", " : "") + axis_columns[i] + "=" + FormatNumber(axes[i][idx[i]]);
    }
    return text;
  };
  std::vector<double> values(total, 0.0);
  std::vector<int> given_on(total, 0);
  std::vector<InputIssue> issues;
  for (const CsvRow& row : rows) {
    std::size_t index = 0;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const auto at = std::lower_bound(axes[i].begin(), axes[i].end(), row.x[i]);
      index = index * axes[i].size() + static_cast<std::size_t>(at - axes[i].begin());
    }
    if (given_on[index] != 0) {
      if (issues.size() < kMaxIssues) {
        issues.push_back({path, table_name + " row", row.line, describe(index),
                          "each grid point once (this one is also on line " +
                              std::to_string(given_on[index]) + ")"});
      }
      continue;
    }
    given_on[index] = row.line;
    values[index] = row.value;
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  const auto missing = std::find(given_on.begin(), given_on.end(), 0);
  if (missing != given_on.end()) {
    const auto n_missing = std::count(given_on.begin(), given_on.end(), 0);
    std::string shape;
    for (std::size_t i = 0; i < axes.size(); ++i) shape += (i > 0 ? " x " : "") + std::to_string(axes[i].size());
    throw InputError(InputIssue{
        path, table_name + " row", 0, "",
        "a row for every combination of the axis values (" + shape + " = " + std::to_string(total) +
            " grid points; " + std::to_string(n_missing) + " missing, e.g. " +
            describe(static_cast<std::size_t>(missing - given_on.begin())) + ")"});
  }
  return values;
}

}  // namespace

Table ReadTableCsv(const std::filesystem::path& file, const std::string& table_name,
                   const std::vector<std::string>& axis_columns, const std::string& value_column,
                   Interpolation mode) {
  const std::string path = file.string();
  const int n_axes = static_cast<int>(axis_columns.size());
  if (n_axes < 1 || n_axes > kMaxTableDimension) {
    throw InputError(InputIssue{path, table_name, 0, std::to_string(n_axes) + " axis columns",
                                "1 to " + std::to_string(kMaxTableDimension) + " axis columns"});
  }
  const std::string text = ReadInputFile(file, "CSV table file");
  const std::vector<std::string_view> lines = SplitLines(text);
  std::vector<std::string> wanted = axis_columns;
  wanted.push_back(value_column);
  const CsvHeader header = ReadHeader(lines, path, table_name, wanted);
  const std::vector<CsvRow> rows = ReadRows(lines, header, path, table_name, wanted, n_axes);
  std::vector<std::vector<double>> axes = ReadAxes(rows, path, table_name, axis_columns);
  std::vector<double> values = GridValues(rows, axes, path, table_name, axis_columns);
  return BuildTable(path, [&] {
    return Table(table_name, std::move(axes), std::move(values), mode);
  });
}

}  // namespace sixdof
