#include "legacy/fortran_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sixdof::deck {

std::string FormatE(double value, int width, int decimals) {
  if (value == 0.0) value = 0.0;  // -0 -> 0
  if (!std::isfinite(value)) return std::string(static_cast<std::size_t>(width), '*');
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*E", decimals, value);
  std::string text(buffer);
  const std::size_t e = text.find('E');
  const std::string mantissa = text.substr(0, e);
  const int exponent = std::atoi(text.c_str() + e + 1);
  char exp_text[16];
  if (std::abs(exponent) <= 99) {
    std::snprintf(exp_text, sizeof exp_text, "E%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  } else {
    std::snprintf(exp_text, sizeof exp_text, "%c%03d", exponent < 0 ? '-' : '+', std::abs(exponent));
  }
  text = mantissa + exp_text;
  if (static_cast<int>(text.size()) > width) return std::string(static_cast<std::size_t>(width), '*');
  return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

std::string FormatI(long value, int width) {
  const std::string text = std::to_string(value);
  if (static_cast<int>(text.size()) > width) return std::string(static_cast<std::size_t>(width), '*');
  return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

void Printer::Record(const std::string& record) {
  if (record.empty()) {
    text_ += '\n';
    return;
  }
  const std::string line = record.substr(1);
  switch (record[0]) {
    case '0': text_ += "\n" + line + "\n"; break;
    case '1': text_ += "\f" + line + "\n"; break;
    default: text_ += line + "\n"; break;
  }
}

std::string Centre(const std::string& label, int width) {
  if (static_cast<int>(label.size()) >= width) return label.substr(0, static_cast<std::size_t>(width));
  const int left = (width - static_cast<int>(label.size())) / 2;
  return std::string(static_cast<std::size_t>(left), ' ') + label +
         std::string(static_cast<std::size_t>(width - left) - label.size(), ' ');
}

}  // namespace sixdof::deck
