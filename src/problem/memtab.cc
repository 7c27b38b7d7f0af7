#include "sixdof/problem/table_io.h"

#include <algorithm>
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
#include "sixdof/core/format_number.h"
#include "sixdof/input/fortran_fields.h"
#include "sixdof/input/input_file.h"
#include "problem/table_build.h"

namespace sixdof {
namespace {

// ---------------------------------------------------------------------------------------------
// MEMTAB reader

constexpr int kIntWidth = 5;     // 14I5
constexpr int kIntFields = 14;
constexpr int kRealWidth = 12;   // 6E12.7
constexpr int kRealFields = 6;

class MemtabReader {
 public:
  MemtabReader(const std::vector<std::string_view>& lines, const std::string& source,
               const std::string& table)
      : lines_(lines), source_(source), table_(table) {}

  Table Read(int* line, Interpolation mode) {
    line_ = *line;
    const std::vector<long> n = ReadControlCard();
    std::vector<std::vector<double>> axes(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) axes[i] = ReadBreakpoints(static_cast<int>(i), n);
    std::vector<double> values = ReadValues(n);
    *line = line_;
    return BuildTable(source_,
                      [&] { return Table(table_, std::move(axes), std::move(values), mode); });
  }

 private:
  [[noreturn]] void FieldError(int line, int field, int width, const std::string& text,
                               const std::string& what, std::string expected) const {
    const int first = 1 + field * width;
    throw InputError(InputIssue{source_,
                                table_ + " card " + std::to_string(line) + " columns " +
                                    std::to_string(first) + "-" +
                                    std::to_string(first + width - 1) +
                                    (what.empty() ? "" : " (" + what + ")"),
                                line, "'" + text + "'", std::move(expected)});
  }

  [[noreturn]] void MissingCard(const std::string& expected) const {
    throw InputError(InputIssue{source_, table_ + " card " + std::to_string(line_), 0, "",
                                expected + "; the text ends after line " +
                                    std::to_string(lines_.size())});
  }

  std::string_view Card(const std::string& expected) {
    if (line_ < 1 || line_ > static_cast<int>(lines_.size())) MissingCard(expected);
    return lines_[static_cast<std::size_t>(line_ - 1)];
  }

  std::vector<long> ReadControlCard() {
    const std::string_view card =
        Card("a MEMTAB control card: L, N, M, n_1..n_N in FORMAT(14I5)");
    auto field = [&](int k) { return CardField(card, 1 + k * kIntWidth, kIntWidth); };
    auto integer = [&](int k, const std::string& what, bool blank_is_zero) {
      const std::string text = field(k);
      long v = 0;
      std::string why;
      switch (ParseFortranInt(text, kMemtabInt, &v, &why)) {
        case FieldStatus::kOk: return v;
        case FieldStatus::kBlank:
          if (blank_is_zero) return 0L;
          FieldError(line_, k, kIntWidth, text, what,
                     "14I5 field: an integer (the field is blank)");
        case FieldStatus::kError: FieldError(line_, k, kIntWidth, text, what, why);
      }
      return v;
    };
    const long l = integer(0, "L", true);
    if (l != 0) FieldError(line_, 0, kIntWidth, field(0), "L", "L=0 all cases");
    const long n_vars = integer(1, "N", false);
    if (n_vars < 1 || n_vars > kMaxTableDimension) {
      FieldError(line_, 1, kIntWidth, field(1), "N",
                 "N = number of independent variables, 1 to " +
                     std::to_string(kMaxTableDimension));
    }
    const long m = integer(2, "M", false);
    if (m != 1) {
      FieldError(line_, 2, kIntWidth, field(2), "M", "M=1 (each table contains only 1 function)");
    }
    std::vector<long> n(static_cast<std::size_t>(n_vars));
    for (int i = 0; i < n_vars; ++i) {
      const std::string what = "n_" + std::to_string(i + 1);
      n[i] = integer(3 + i, what, false);
      if (n[i] < 2) {
        FieldError(line_, 3 + i, kIntWidth, field(3 + i), what,
                   "n_i >= 2 (at least 2 values of each independent variable)");
      }
    }
    for (int k = 3 + static_cast<int>(n_vars); k < kIntFields; ++k) {
      const std::string text = field(k);
      if (text.find_first_not_of(' ') != std::string::npos) {
        FieldError(line_, k, kIntWidth, text, "",
                   "blank: N = " + std::to_string(n_vars) + " uses columns 1-" +
                       std::to_string((3 + n_vars) * kIntWidth) + " of the control card");
      }
    }
    std::size_t total = 1;
    const std::uintmax_t limit = CurrentInputPolicy().max_table_points;
    for (long ni : n) {
      total *= static_cast<std::size_t>(ni);
      if (total > limit) {
        FieldError(line_, 3, kIntWidth, field(3), "n_1..n_N",
                   "a table of at most " + std::to_string(limit) +
                       " values (--max-table-points raises the limit)");
      }
    }
    ++line_;
    return n;
  }

  /// Reads one 6E12.7 field that must hold a number.
  double Number(std::string_view card, int k, const std::string& what) {
    const std::string text = CardField(card, 1 + k * kRealWidth, kRealWidth);
    double v = 0.0;
    std::string why;
    switch (ParseFortranReal(text, kMemtabReal, &v, &why)) {
      case FieldStatus::kOk: return v;
      case FieldStatus::kBlank:
        FieldError(line_, k, kRealWidth, text, what,
                   "6E12.7 field: a number (the field is blank; only the fields after the last "
                   "number of a group may be)");
      case FieldStatus::kError: FieldError(line_, k, kRealWidth, text, what, why);
    }
    return v;
  }

  bool Blank(std::string_view card, int k) const {
    return CardField(card, 1 + k * kRealWidth, kRealWidth).find_first_not_of(' ') ==
           std::string::npos;
  }

  std::vector<double> ReadBreakpoints(int i, const std::vector<long>& n) {
    const long count = n[static_cast<std::size_t>(i)];
    const std::string var = "variable " + std::to_string(i + 1);
    std::vector<double> b;
    b.reserve(static_cast<std::size_t>(count));
    int prev_line = 0;
    int prev_field = 0;
    while (static_cast<long>(b.size()) < count) {
      const std::string_view card =
          Card("a 6E12.7 card of breakpoints of " + var + " (n_" + std::to_string(i + 1) +
               " = " + std::to_string(count) + ")");
      for (int k = 0; k < kRealFields; ++k) {
        if (static_cast<long>(b.size()) == count) {
          if (!Blank(card, k)) {
            FieldError(line_, k, kRealWidth, CardField(card, 1 + k * kRealWidth, kRealWidth), "",
                       "blank: " + var + " has n_" + std::to_string(i + 1) + " = " +
                           std::to_string(count) +
                           " values, and values of 2 different independent variables may not "
                           "appear on the same card");
          }
          continue;
        }
        const std::string what =
            var + " breakpoint " + std::to_string(b.size() + 1) + " of " + std::to_string(count);
        const double v = Number(card, k, what);
        if (!b.empty() && !(v > b.back())) {
          FieldError(line_, k, kRealWidth, CardField(card, 1 + k * kRealWidth, kRealWidth), what,
                     "breakpoints strictly increasing (distinct, in ascending order): greater "
                     "than the previous one, " +
                         FormatNumber(b.back()) + " on card " + std::to_string(prev_line) +
                         " columns " + std::to_string(1 + prev_field * kRealWidth) + "-" +
                         std::to_string((prev_field + 1) * kRealWidth));
        }
        b.push_back(v);
        prev_line = line_;
        prev_field = k;
      }
      ++line_;
    }
    return b;
  }

  std::vector<double> ReadValues(const std::vector<long>& n) {
    std::size_t total = 1;
    for (long ni : n) total *= static_cast<std::size_t>(ni);
    const std::size_t block = static_cast<std::size_t>(n.back());
    std::vector<double> v;
    v.reserve(total);
    while (v.size() < total) {
      const std::string_view card =
          Card("a 6E12.7 card of function values (" + std::to_string(v.size()) + " of " +
               std::to_string(total) + " read)");
      bool rest_blank = false;  // the rest of this card is blank (table or block complete)
      for (int k = 0; k < kRealFields; ++k) {
        const std::string text = CardField(card, 1 + k * kRealWidth, kRealWidth);
        const bool blank = text.find_first_not_of(' ') == std::string::npos;
        if (rest_blank) {
          if (!blank) {
            FieldError(line_, k, kRealWidth, text, "",
                       v.size() == total
                           ? "blank: the table's " + std::to_string(total) +
                                 " values end in the previous field"
                           : "blank: the block ended before this field and the card was "
                             "left blank after it; the next block starts on a new card");
          }
          continue;
        }
        if (v.size() == total) {
          rest_blank = true;
          --k;  // check this field as part of the blank rest
          continue;
        }
        if (blank && k > 0 && v.size() % block == 0) {
          rest_blank = true;  // a block ended here; the next one starts on a new card
          --k;
          continue;
        }
        v.push_back(Number(card, k, ValueName(v.size(), n, total)));
      }
      ++line_;
    }
    return v;
  }

  static std::string ValueName(std::size_t index, const std::vector<long>& n, std::size_t total) {
    std::vector<std::size_t> idx(n.size());
    std::size_t rest = index;
    for (std::size_t i = n.size(); i-- > 0;) {
      idx[i] = rest % static_cast<std::size_t>(n[i]) + 1;
      rest /= static_cast<std::size_t>(n[i]);
    }
    std::string text = "value " + std::to_string(index + 1) + " of " + std::to_string(total) +
                       ", at breakpoints ";
    for (std::size_t i = 0; i < idx.size(); ++i) {
      text += (i > 0 ? ", " : "") + std::to_string(idx[i]);
    }
    return text;
  }

  const std::vector<std::string_view>& lines_;
  const std::string& source_;
  const std::string& table_;
  int line_ = 0;
};

void AppendCards(const std::vector<double>& numbers, std::string* out) {
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    *out += Pad(FormatReal12(numbers[k]), kRealWidth);
    if (k % kRealFields == kRealFields - 1 || k + 1 == numbers.size()) *out += '\n';
  }
}

}  // namespace

Table ParseMemtabTable(std::string_view text, const std::string& source_name, int* line,
                       const std::string& table_name, Interpolation mode) {
  const std::vector<std::string_view> lines = SplitLines(text);
  return MemtabReader(lines, source_name, table_name).Read(line, mode);
}

std::vector<Table> ParseMemtabTables(std::string_view text, const std::string& source_name,
                                     int first_line, std::span<const std::string> table_names,
                                     int* next_line, Interpolation mode) {
  const std::vector<std::string_view> lines = SplitLines(text);
  std::vector<Table> tables;
  tables.reserve(table_names.size());
  int line = first_line;
  for (const std::string& name : table_names) {
    tables.push_back(MemtabReader(lines, source_name, name).Read(&line, mode));
  }
  if (next_line != nullptr) *next_line = line;
  return tables;
}

std::string FormatMemtabTable(const Table& table) {
  if (table.empty()) std::abort();
  std::string out;
  char field[32];
  auto put_int = [&](long v) {
    std::snprintf(field, sizeof field, "%5ld", v);
    out += field;
  };
  put_int(0);
  put_int(table.dimension());
  put_int(1);
  for (const auto& axis : table.axes()) put_int(static_cast<long>(axis.size()));
  out += '\n';
  for (const auto& axis : table.axes()) AppendCards(axis, &out);
  AppendCards(table.values(), &out);
  return out;
}

}  // namespace sixdof
