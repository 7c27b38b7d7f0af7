#pragma once
// Fortran output editing for the legacy listing: 1PEw.d and Iw fields, and printer carriage
// control (the first character of a record: ' ' single space, '0' double space, '1' new
// page), rendered as text: '0' -> a blank line first, '1' -> a form feed first.

#include <string>
#include <vector>

namespace sixdof::deck {

/// 1PEw.d: one digit before the point, d after, exponent E+dd (or +ddd when |exp| > 99, as
/// Fortran writes it); right-justified in w columns; w asterisks when it does not fit. -0 is
/// written as 0.
std::string FormatE(double value, int width, int decimals);

/// Iw: right-justified; w asterisks when it does not fit.
std::string FormatI(long value, int width);

/// Records as a printer prints them.
class Printer {
 public:
  /// Appends a record; its first character is the carriage control (an empty record is a
  /// single-spaced blank line).
  void Record(const std::string& record);
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Centres `label` in a field of `width` columns (left-biased; truncated if longer).
std::string Centre(const std::string& label, int width);

}  // namespace sixdof::deck
