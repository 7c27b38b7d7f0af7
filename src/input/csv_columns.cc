#include "sixdof/input/csv_columns.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>
#include <istream>
#include <string>
#include <utility>

#include "sixdof/core/error.h"

namespace sixdof {
namespace {

constexpr std::size_t kMaxIssues = 20;

std::string Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const std::size_t last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

/// A header cell that can be a column name: letters, digits and '_', at most 64 characters.
bool LooksLikeColumnName(const std::string& cell) {
  return !cell.empty() && cell.size() <= 64 &&
         std::all_of(cell.begin(), cell.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

/// The header line and the column of each request (npos: absent).
std::vector<std::size_t> ReadHeader(const std::vector<std::string_view>& lines,
                                    const std::string& file, const std::string& key_prefix,
                                    const std::vector<CsvColumnRequest>& requests,
                                    std::size_t* index, CsvColumns* out) {
  *index = FindCsvHeader(lines);
  if (*index == lines.size()) {
    throw InputError(InputIssue{file, key_prefix, 0, "",
                                "a header line naming the columns (the file has none)"});
  }
  out->header_line = static_cast<int>(*index) + 1;
  out->header = SplitCsvLine(lines[*index]);
  const std::vector<std::string>& cells = out->header;
  std::vector<std::size_t> column(requests.size(), std::string::npos);
  std::vector<InputIssue> issues;
  for (std::size_t w = 0; w < requests.size(); ++w) {
    const std::string& name = requests[w].name;
    const std::string key = key_prefix + " column " + name;
    const auto earlier = requests.begin() + static_cast<long>(w);
    if (std::find_if(requests.begin(), earlier, [&](const CsvColumnRequest& r) {
          return r.name == name;
        }) != earlier) {
      issues.push_back({file, key, out->header_line, name,
                        "distinct axis and value columns (" + name + " is named twice)"});
      continue;
    }
    const auto first = std::find(cells.begin(), cells.end(), name);
    if (first == cells.end()) {
      if (!requests[w].required) continue;
      issues.push_back({file, key, out->header_line, "",
                        "a column named '" + name + "' in the header (" + DescribeCsvHeader(cells) + ")"});
    } else if (std::find(first + 1, cells.end(), name) != cells.end()) {
      issues.push_back({file, key, out->header_line, name,
                        "a column name given once in the header (" + DescribeCsvHeader(cells) + ")"});
    } else {
      column[w] = static_cast<std::size_t>(first - cells.begin());
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return column;
}

constexpr int kEnd = std::char_traits<char>::eof();

/// The record rule of ReadCsvRecord over a character source: next() takes the next character
/// (kEnd at the end), peek() shows it without taking it.
template <typename Next, typename Peek>
bool ParseCsvRecord(Next next, Peek peek, std::vector<std::string>* cells, int* line) {
  cells->assign(1, "");
  bool quoted = false, any = false;
  for (int c; (c = next()) != kEnd;) {
    any = true;
    if (c == '\n' && line != nullptr) ++*line;
    if (quoted && c == '"' && peek() == '"') cells->back() += static_cast<char>(next());
    else if (c == '"') quoted = !quoted;
    else if (!quoted && c == ',') cells->emplace_back();
    else if (!quoted && c == '\n') break;
    else if (quoted || c != '\r') cells->back() += static_cast<char>(c);
  }
  for (std::string& cell : *cells) cell = Trim(cell);
  return any;
}

}  // namespace

bool ReadCsvRecord(std::istream& in, std::vector<std::string>* cells, int* line) {
  std::streambuf* buf = in.rdbuf();
  return ParseCsvRecord([buf] { return buf->sbumpc(); }, [buf] { return buf->sgetc(); }, cells, line);
}

std::vector<std::string> SplitCsvLine(std::string_view line) {
  std::vector<std::string> cells;
  // Without quotes or line-break characters the rule reduces to the trimmed pieces between
  // commas: one copy per cell instead of one append per character (a third of the
  // instructions for a measurement file's rows). A loop, not find_first_of, which calls
  // memchr on the three characters for every character of the line.
  if (std::none_of(line.begin(), line.end(), [](char c) { return c == '"' || c == '\r' || c == '\n'; })) {
    cells.reserve(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1);
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
      if (comma == std::string_view::npos) return cells;
      start = comma + 1;
    }
  }
  std::size_t i = 0;
  const auto peek = [&] { return i < line.size() ? static_cast<unsigned char>(line[i]) : kEnd; };
  const auto next = [&] {
    const int c = peek();
    if (c != kEnd) ++i;
    return c;
  };
  ParseCsvRecord(next, peek, &cells, nullptr);
  return cells;
}

bool IsCsvSkippedLine(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

std::size_t FindCsvHeader(const std::vector<std::string_view>& lines) {
  std::size_t index = 0;
  while (index < lines.size() && IsCsvSkippedLine(lines[index])) ++index;
  return index;
}

bool ParseFiniteNumber(std::string_view s, double* out) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string DescribeCsvHeader(const std::vector<std::string>& header) {
  if (!std::all_of(header.begin(), header.end(), LooksLikeColumnName)) {
    return "the first line is not a header of column names: is this a CSV table?";
  }
  std::string text = "columns: ";
  for (std::size_t i = 0; i < header.size(); ++i) text += (i > 0 ? ", " : "") + header[i];
  return text;
}

CsvColumns ReadCsvColumns(const std::vector<std::string_view>& lines, const std::string& file,
                          const std::string& key_prefix,
                          const std::vector<CsvColumnRequest>& requests, std::size_t max_rows) {
  CsvColumns out;
  std::size_t index = 0;
  const std::vector<std::size_t> column =
      ReadHeader(lines, file, key_prefix, requests, &index, &out);
  for (std::size_t c : column) out.present.push_back(c != std::string::npos);
  std::vector<InputIssue> issues;
  for (std::size_t li = index + 1; li < lines.size() && issues.size() < kMaxIssues; ++li) {
    if (IsCsvSkippedLine(lines[li])) continue;
    const int line = static_cast<int>(li) + 1;
    if (out.rows() == max_rows) {
      throw InputError(InputIssue{file, key_prefix, line, "",
                                  "a file of at most " + std::to_string(max_rows) +
                                      " data rows (--max-table-points raises the limit)"});
    }
    const std::vector<std::string> cells = SplitCsvLine(lines[li]);
    if (cells.size() != out.header.size()) {
      issues.push_back({file, key_prefix + " row", line, std::to_string(cells.size()) + " cells",
                        std::to_string(out.header.size()) + " cells, as in the header on line " +
                            std::to_string(out.header_line)});
      continue;
    }
    out.row_lines.push_back(line);
    for (std::size_t w = 0; w < requests.size(); ++w) {
      double v = std::nan("");
      if (column[w] != std::string::npos) {
        const std::string& cell = cells[column[w]];
        const bool blank = cell.empty() && requests[w].blank_allowed;
        if (!blank && !ParseFiniteNumber(cell, &v)) {
          issues.push_back({file, key_prefix + " column " + requests[w].name, line, cell,
                            requests[w].blank_allowed ? "a finite number, or nothing (not given)"
                                                      : "a finite number"});
        }
      }
      out.values.push_back(v);
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return out;
}

}  // namespace sixdof
