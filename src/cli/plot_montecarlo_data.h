#pragma once
// Reading the result folder of `sixdof montecarlo` for its plots: the small CSV files
// (summary.csv, ellipses.csv, point.csv: quote-aware records), one pass over samples.csv
// (per metric the count and range of the ok samples, and the impact points' bounding box).
// Used by plot_montecarlo.cc (statistics.json through cli/result_text.h).

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sixdof::cli {

using Row = std::vector<std::string>;

/// The number `text` is in full (strtod), else nullopt.
std::optional<double> ParseNumber(const std::string& text);
/// The fields joined by commas.
std::string Join(const Row& fields);
/// 1-based column of `name` in a header, 0 when absent.
int Find(const Row& header, const std::string& name);
/// Field `column` (1-based) of a record: "" when absent; as a number, NaN when not one.
std::string Text(const Row& row, int column);
double Cell(const Row& row, int column);

/// The records (but blank lines) of a small CSV file whose header, into *header, must hold
/// `columns`: InputError naming the file and `what` else.
std::vector<Row> ReadTable(const std::filesystem::path& file, const Row& columns, const std::string& what,
                           Row* header);

/// One row of summary.csv, and what the ok samples of samples.csv hold of it.
struct Metric {
  int index = 0;                     ///< 1-based row: names the figures
  std::string name, input;           ///< input: the most influential one, "" without inputs
  int column = 0, input_column = 0;  ///< in samples.csv
  std::array<double, 8> stats{};     ///< n, mean, std, p1, p5, p50, p95, p99
  std::optional<double> above, below;
  double rho = std::numeric_limits<double>::quiet_NaN();
  long ok = 0;  ///< ok samples with a finite value, and their range
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
};

/// The metrics of summary.csv, whose columns must name columns of `samples` (the header of
/// samples.csv); InputError naming the file, the field and what was expected else.
std::vector<Metric> ReadSummary(const std::filesystem::path& file, const Row& samples);

/// A bounding box in the north/east plane.
struct Box {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double n0 = kInf, n1 = -kInf, e0 = kInf, e1 = -kInf;
  void Add(double n, double e, double r = 0) {
    n0 = std::min(n0, n - r), n1 = std::max(n1, n + r), e0 = std::min(e0, e - r), e1 = std::max(e1, e + r);
  }
};

/// One pass over samples.csv: per metric the count and range of the ok samples' finite values;
/// returns the count of ok samples with a finite impact point, each added to *box.
long ScanSamples(const std::filesystem::path& file, int status, int north, int east, std::vector<Metric>* metrics,
                 Box* box);


}  // namespace sixdof::cli
