#include "cli/plot_montecarlo_data.h"

#include "cli/result_text.h"
#include "sixdof/input/csv_columns.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <utility>

#include "sixdof/core/error.h"

namespace sixdof::cli {
namespace {

namespace fs = std::filesystem;

const Row kSummaryColumns = {"metric", "column", "n", "mean", "std", "p1", "p5", "p50", "p95", "p99",
                             "above", "below", "influential_input", "influential_column", "rank_correlation"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


}  // namespace

std::optional<double> ParseNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

std::string Join(const Row& fields) {
  std::string text;
  for (const std::string& f : fields) text += (text.empty() ? "" : ",") + f;
  return text;
}

int Find(const Row& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? 0 : static_cast<int>(it - header.begin()) + 1;
}

std::string Text(const Row& row, int column) {
  return column < 1 || static_cast<std::size_t>(column) > row.size() ? "" : row[std::size_t(column) - 1];
}
double Cell(const Row& row, int column) { return ParseNumber(Text(row, column)).value_or(kNaN); }

std::vector<Row> ReadTable(const fs::path& file, const Row& columns, const std::string& what, Row* header) {
  std::ifstream in(file, std::ios::binary);
  const std::string expected = what + " with the columns " + Join(columns);
  if (!in) throw InputError(InputIssue{file.string(), "", 0, "", expected + " (no such file)"});
  if (!ReadCsvRecord(in, header) ||
      !std::all_of(columns.begin(), columns.end(), [&](const auto& c) { return Find(*header, c) > 0; }))
    throw InputError(InputIssue{file.string(), "", 1, Join(*header), expected});
  std::vector<Row> rows;
  for (Row f; ReadCsvRecord(in, &f);)
    if (f.size() > 1 || !f[0].empty()) rows.push_back(f);
  return rows;
}

std::vector<Metric> ReadSummary(const fs::path& file, const Row& samples) {
  const std::string what = "summary.csv written by sixdof montecarlo";
  Row header;
  const std::vector<Row> rows = ReadTable(file, kSummaryColumns, what, &header);
  if (header != kSummaryColumns || rows.empty())
    throw InputError(InputIssue{file.string(), "", rows.empty() ? 2 : 1, rows.empty() ? "" : Join(header),
                                what + ": the header " + Join(kSummaryColumns) + ", a row per metric"});
  std::vector<Metric> metrics;
  for (const Row& f : rows) {
    Metric m;
    m.index = static_cast<int>(metrics.size()) + 1;
    const auto bad = [&](std::size_t i, const std::string& expected) {
      return InputError(InputIssue{file.string(), i < f.size() ? kSummaryColumns[i] : "", m.index + 1,
                                   i < f.size() ? f[i] : Join(f), expected + " (" + what + ")"});
    };
    if (f.size() != kSummaryColumns.size()) throw bad(99, "15 fields: " + Join(kSummaryColumns));
    const auto column = [&](std::size_t i, const std::string& name) {  // must name the column
      const double c = Cell(f, static_cast<int>(i) + 1);
      if (!(c >= 1 && c <= static_cast<double>(samples.size()) && c == std::floor(c)) ||
          samples[std::size_t(c) - 1] != name)
        throw bad(i, "the 1-based column of " + name + " in the header of samples.csv");
      return static_cast<int>(c);
    };
    m.name = f[0];
    m.column = column(1, m.name);
    for (std::size_t i = 2; i < 15; ++i) {
      if (i < 10 ? !ParseNumber(f[i]) : i != 12 && i != 13 && !f[i].empty() && !ParseNumber(f[i]))
        throw bad(i, i < 10 ? "a number (NaN without ok samples)" : "a number, or empty");
      if (i < 10) m.stats[i - 2] = *ParseNumber(f[i]);
    }
    m.above = ParseNumber(f[10]), m.below = ParseNumber(f[11]);
    if (!f[12].empty()) m.input = f[12], m.input_column = column(13, m.input), m.rho = Cell(f, 15);
    metrics.push_back(std::move(m));
  }
  return metrics;
}

long ScanSamples(const fs::path& file, int status, int north, int east, std::vector<Metric>* metrics,
                 Box* box) {
  std::ifstream in(file, std::ios::binary);
  Row f;
  ReadCsvRecord(in, &f);  // the header
  long points = 0;
  while (ReadCsvRecord(in, &f)) {
    if (Text(f, status) != "ok") continue;
    for (Metric& m : *metrics) {
      const double v = Cell(f, m.column);
      if (std::isfinite(v)) ++m.ok, m.min = std::min(m.min, v), m.max = std::max(m.max, v);
    }
    const double n = Cell(f, north), e = Cell(f, east);
    if (std::isfinite(n) && std::isfinite(e)) ++points, box->Add(n, e);
  }
  return points;
}

}  // namespace sixdof::cli
