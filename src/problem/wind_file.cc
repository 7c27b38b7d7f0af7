// Wind table CSV files (weather_files.h): altitude_m and one pair of speed/from-azimuth or
// north/east columns, read through input/csv_columns.h and checked with their lines.

#include <utility>

#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/input/csv_columns.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"
#include "sixdof/problem/weather_files.h"

namespace sixdof {
namespace {

enum Column { kAltitude, kSpeed, kFromAzimuth, kNorth, kEast };

const std::vector<CsvColumnRequest>& Requests() {
  static const std::vector<CsvColumnRequest> requests = {{"altitude_m", true},
                                                         {"speed_mps", false},
                                                         {"from_azimuth_deg", false},
                                                         {"north_mps", false},
                                                         {"east_mps", false}};
  return requests;
}

constexpr const char* kPairs =
    "exactly one pair of columns: speed_mps and from_azimuth_deg (the direction it blows from), "
    "or north_mps and east_mps (toward which it blows)";

/// The pair of value columns the header has.
std::pair<Column, Column> ChoosePair(const CsvColumns& csv, const std::string& file) {
  const bool polar = csv.present[kSpeed] || csv.present[kFromAzimuth];
  const bool cartesian = csv.present[kNorth] || csv.present[kEast];
  const bool whole = polar ? csv.present[kSpeed] && csv.present[kFromAzimuth]
                           : csv.present[kNorth] && csv.present[kEast];
  if (polar == cartesian || !whole) {
    throw InputError(InputIssue{file, "wind column", csv.header_line, "",
                                std::string(kPairs) + " (" + DescribeCsvHeader(csv.header) + ")"});
  }
  return polar ? std::pair{kSpeed, kFromAzimuth} : std::pair{kNorth, kEast};
}

}  // namespace

WindSpec ReadWindTableFile(const std::filesystem::path& file, const std::string& display_name) {
  const std::string text = ReadInputFile(file, "wind table file");
  const CsvColumns csv = ReadCsvColumns(SplitLines(text), display_name, "wind", Requests(),
                                        CurrentInputPolicy().max_table_points);
  const auto [first, second] = ChoosePair(csv, display_name);
  if (csv.rows() < 2) {
    throw InputError(InputIssue{display_name, "wind", csv.header_line,
                                std::to_string(csv.rows()) + (csv.rows() == 1 ? " row" : " rows"),
                                "at least 2 rows (altitude breakpoints)"});
  }
  WindSpec w;
  std::vector<InputIssue> issues;
  const auto key = [](Column c) { return "wind column " + Requests()[c].name; };
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    const int line = csv.row_lines[r];
    const double h = csv.At(r, kAltitude);
    if (r > 0 && !(h > w.altitude_m.back())) {
      issues.push_back({display_name, key(kAltitude), line, FormatNumber(h),
                        "an altitude above the row before's (line " +
                            std::to_string(csv.row_lines[r - 1]) + ": " +
                            FormatNumber(w.altitude_m.back()) + ")"});
    }
    if (first == kSpeed && csv.At(r, kSpeed) < 0.0) {
      issues.push_back({display_name, key(kSpeed), line, FormatNumber(csv.At(r, kSpeed)),
                        "a wind speed >= 0"});
    }
    w.altitude_m.push_back(h);
    (first == kSpeed ? w.speed_mps_table : w.north_mps_table).push_back(csv.At(r, first));
    (first == kSpeed ? w.from_azimuth_deg_table : w.east_mps_table).push_back(csv.At(r, second));
    if (issues.size() >= 20) break;
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  return w;
}

}  // namespace sixdof
