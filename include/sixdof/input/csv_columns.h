#pragma once
// The one reader of named numeric columns in a CSV input file (aerodynamic tables, sounding
// and wind files): the header line, the columns a reader asks for, and their numbers per
// row, every malformed cell an issue naming the file, line, column and text. Its splitter and
// number rule are those of every other CSV reader too (measurements, thrust curves, the
// result files that the plots and the export read).
//
// Format: lines that are blank or start with '#' (after blanks) are skipped; the first other
// line is the header. Cells are separated by commas outside double quotes, surrounding blanks
// and the quotes are dropped ("" inside quotes is one quote). Every row has as many cells as
// the header. Columns not asked for are ignored (they may hold text).

#include <cstddef>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof {

/// One column a reader asks for.
struct CsvColumnRequest {
  std::string name;
  bool required = true;        ///< absent from the header: an issue
  bool blank_allowed = false;  ///< an empty cell reads as NaN (a value not given)
};

/// The columns asked for, as read.
struct CsvColumns {
  int header_line = 0;
  std::vector<std::string> header;  ///< every cell of the header line
  std::vector<bool> present;        ///< per request: named in the header
  std::vector<int> row_lines;       ///< 1-based line of each data row
  std::vector<double> values;       ///< row-major, one per request; NaN: blank or absent

  std::size_t rows() const { return row_lines.size(); }
  double At(std::size_t row, std::size_t request) const {
    return values[row * present.size() + request];
  }
};

/// Reads the columns `requests` from the lines of a CSV file. Issues (thrown together as one
/// InputError, at most 20) name `file` and a key `<key_prefix> column <name>` (a cell, a
/// header column) or `<key_prefix> row` (a row's cell count), `<key_prefix>` alone for a
/// file without a header: no header line; a required column missing (the header's columns
/// listed when they look like names); a column asked for twice or named twice in the
/// header; a row with another number of cells than the header; a cell that is not a finite
/// number (or blank, when allowed); more than `max_rows` data rows.
CsvColumns ReadCsvColumns(const std::vector<std::string_view>& lines, const std::string& file,
                          const std::string& key_prefix,
                          const std::vector<CsvColumnRequest>& requests,
                          std::size_t max_rows = std::numeric_limits<std::size_t>::max());

/// The cells of one CSV line (the format above): separated by commas outside double quotes,
/// blanks and a '\r' around a cell dropped, the quotes removed ("" inside quotes is one
/// quote). A line without a comma is one cell; an empty line is one empty cell.
std::vector<std::string> SplitCsvLine(std::string_view line);

/// The next record of `in` into *cells, by the same rule, read one character at a time (a
/// large file need not be in memory): a quoted cell may also hold line breaks (samples.csv's
/// messages); a '\r' outside quotes is dropped. *line (if not null) counts the line breaks
/// read. False at the end of `in` (*cells is then one empty cell).
bool ReadCsvRecord(std::istream& in, std::vector<std::string>* cells, int* line = nullptr);

/// A line that is blank or starts with '#' (after blanks): neither the header nor a row.
bool IsCsvSkippedLine(std::string_view line);

/// The index in `lines` of the header (the first line not skipped), lines.size() when none.
std::size_t FindCsvHeader(const std::vector<std::string_view>& lines);

/// A whole cell as a finite number (C locale, an optional leading '+'): the cells' number rule.
bool ParseFiniteNumber(std::string_view text, double* out);

/// "columns: a, b, c" of a header for a message; a note instead when the line does not look
/// like a header of names (another kind of file), whose content is never echoed.
std::string DescribeCsvHeader(const std::vector<std::string>& header);

}  // namespace sixdof
