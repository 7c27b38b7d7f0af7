#include "sixdof/input/fortran_fields.h"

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

#include "sixdof/core/format_number.h"

namespace sixdof {

/// Lines of `text` without their '\n' (and a '\r' before it); a final '\n' ends the last line.
std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

// ---------------------------------------------------------------------------------------------
// Fortran fixed-column fields


/// Columns [first, first + width) (1-based) of a card, padded with blanks.
std::string CardField(std::string_view card, int first, int width) {
  std::string field(static_cast<std::size_t>(width), ' ');
  for (int c = 0; c < width; ++c) {
    const std::size_t at = static_cast<std::size_t>(first - 1 + c);
    if (at < card.size()) field[c] = card[at];
  }
  return field;
}

/// Leading blanks ignored, blanks between characters read as zeros; `trailing` receives the
/// number of blanks after the last character. Returns false for an all-blank field.
bool CompactField(const std::string& field, std::string* out, int* trailing) {
  const std::size_t first = field.find_first_not_of(' ');
  if (first == std::string::npos) return false;
  const std::size_t last = field.find_last_not_of(' ');
  *out = field.substr(first, last - first + 1);
  std::replace(out->begin(), out->end(), ' ', '0');
  *trailing = static_cast<int>(field.size() - 1 - last);
  return true;
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

/// An Ew.d input field. On kError `why` says what was expected.
FieldStatus ParseFortranReal(const std::string& field, const FortranEdit& edit, double* value,
                             std::string* why) {
  const std::string number = std::string(edit.name) + " field: a number";
  if (field.find('\t') != std::string::npos) {
    *why = number + ", padded with blanks, not tab characters (card columns are fixed)";
    return FieldStatus::kError;
  }
  std::string s;
  int trailing = 0;
  if (!CompactField(field, &s, &trailing)) return FieldStatus::kBlank;
  std::size_t pos = 0;
  std::string mantissa;
  if (s[pos] == '+' || s[pos] == '-') {
    if (s[pos] == '-') mantissa += '-';
    ++pos;
  }
  int digits = 0;
  bool point = false;
  while (pos < s.size() && (IsDigit(s[pos]) || s[pos] == '.')) {
    if (s[pos] == '.') {
      if (point) {
        *why = number + " (one decimal point)";
        return FieldStatus::kError;
      }
      point = true;
    } else {
      ++digits;
    }
    mantissa += s[pos++];
  }
  if (digits == 0) {
    *why = number;
    return FieldStatus::kError;
  }
  std::string exponent;
  bool has_exponent = false;
  if (pos < s.size()) {
    has_exponent = true;
    const char c = s[pos];
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd') {
      ++pos;
      if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) exponent += s[pos++];
    } else if (c == '+' || c == '-') {
      exponent += s[pos++];  // Fortran: a signed exponent without its letter, 1.5-03
    } else {
      *why = number;
      return FieldStatus::kError;
    }
    const std::size_t exp_start = pos;
    while (pos < s.size() && IsDigit(s[pos])) exponent += s[pos++];
    if (pos == exp_start || pos != s.size()) {
      *why = number + " (exponent: E, D or a sign, followed by digits)";
      return FieldStatus::kError;
    }
  }
  const std::string w = std::to_string(edit.width), d = std::to_string(edit.decimals);
  if (!point) {
    *why = number + " with a decimal point (without one, Fortran's E" + w + "." + d +
           " scales the digits by 1E-" + d + ")";
    return FieldStatus::kError;
  }
  if (has_exponent && trailing > 0) {
    *why = number + " with its exponent right-justified in the " + w +
           " columns (Fortran reads trailing blanks as zeros of the exponent)";
    return FieldStatus::kError;
  }
  std::string normalized = mantissa;
  if (has_exponent) normalized += "e" + exponent;
  double v = 0.0;
  const auto [ptr, ec] =
      std::from_chars(normalized.data(), normalized.data() + normalized.size(), v);
  if (ec != std::errc() || ptr != normalized.data() + normalized.size() || !std::isfinite(v)) {
    *why = number + " within the range of double";
    return FieldStatus::kError;
  }
  *value = v;
  return FieldStatus::kOk;
}

/// An Iw input field.
FieldStatus ParseFortranInt(const std::string& field, const FortranEdit& edit, long* value,
                            std::string* why) {
  const std::string integer = std::string(edit.name) + " field: an integer";
  if (field.find('\t') != std::string::npos) {
    *why = integer + ", padded with blanks, not tab characters (card columns are fixed)";
    return FieldStatus::kError;
  }
  std::string s;
  int trailing = 0;
  if (!CompactField(field, &s, &trailing)) return FieldStatus::kBlank;
  std::size_t pos = (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (pos == s.size() || !std::all_of(s.begin() + static_cast<long>(pos), s.end(), IsDigit) ||
      s.size() - pos > 9) {
    *why = integer;
    return FieldStatus::kError;
  }
  if (trailing > 0) {
    *why = integer + " right-justified in its " + std::to_string(edit.width) +
           " columns (Fortran reads trailing blanks as zeros)";
    return FieldStatus::kError;
  }
  *value = std::strtol(s.c_str(), nullptr, 10);
  return FieldStatus::kOk;
}

/// A number in at most 12 columns, with a decimal point, readable by ParseFortranReal and by
/// Fortran's E12.7: the shortest exact form if it fits, else the closest that fits.
std::string FormatReal12(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string exact(buf, r.ptr);
  const std::size_t e = exact.find('e');
  std::string mantissa = exact.substr(0, e);
  std::string exponent = e == std::string::npos ? "" : "E" + exact.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  exact = mantissa + exponent;
  if (exact.size() <= 12) return exact;

  std::string best;
  double best_error = INFINITY;
  auto consider = [&](const char* format, int precision) {
    char text[64];
    const int len = std::snprintf(text, sizeof text, format, precision, v);
    if (len <= 0 || len > 12) return;
    const double back = std::strtod(text, nullptr);
    const double error = std::abs(back - v);
    if (error < best_error || (error == best_error && len < static_cast<int>(best.size()))) {
      best_error = error;
      best.assign(text, static_cast<std::size_t>(len));
    }
  };
  for (int p = 0; p <= 17; ++p) {
    consider("%#.*E", p);
    if (std::abs(v) < 1e11) consider("%#.*f", p);
  }
  return best;
}

std::string Pad(const std::string& text, int width) {
  return std::string(static_cast<std::size_t>(std::max(0, width - static_cast<int>(text.size()))),
                     ' ') +
         text;
}


}  // namespace sixdof
