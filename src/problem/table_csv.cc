#include "sixdof/problem/table_io.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/input_file.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/fortran_fields.h"
#include "problem/table_build.h"

namespace sixdof {
namespace {

constexpr std::size_t kMaxIssues = 20;

/// One data row: the axis values and the value, with its line.
struct CsvRow {
  std::array<double, kMaxTableDimension> x{};
  double value = 0.0;
  int line = 0;
};

/// The rows of the axis columns and the value column (`wanted`: the axes, then the value).
std::vector<CsvRow> ReadRows(const std::vector<std::string_view>& lines, const std::string& path,
                             const std::string& table_name, const std::vector<std::string>& wanted,
                             int n_axes) {
  std::vector<CsvColumnRequest> requests;
  for (const std::string& name : wanted) requests.push_back({name});
  const CsvColumns csv = ReadCsvColumns(lines, path, table_name, requests);
  std::vector<CsvRow> rows(csv.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].line = csv.row_lines[r];
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      (w < static_cast<std::size_t>(n_axes) ? rows[r].x[w] : rows[r].value) = csv.At(r, w);
    }
  }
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
  const std::vector<CsvRow> rows = ReadRows(lines, path, table_name, wanted, n_axes);
  std::vector<std::vector<double>> axes = ReadAxes(rows, path, table_name, axis_columns);
  std::vector<double> values = GridValues(rows, axes, path, table_name, axis_columns);
  return BuildTable(path, [&] {
    return Table(table_name, std::move(axes), std::move(values), mode);
  });
}

}  // namespace sixdof
