#include "sixdof/core/format_number.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace sixdof {
namespace {

/// The text of `value` in `buffer` (at least 32 chars: to_chars' longest double is 24).
std::string_view Format(double value, char* buffer, std::size_t size) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";  // also folds -0
  const auto result = std::to_chars(buffer, buffer + size, value);
  return std::string_view(buffer, static_cast<std::size_t>(result.ptr - buffer));
}

}  // namespace

std::string FormatNumber(double value) {
  char buffer[64];
  return std::string(Format(value, buffer, sizeof(buffer)));
}

void AppendNumber(double value, std::string* out) {
  char buffer[64];
  out->append(Format(value, buffer, sizeof(buffer)));
}

}  // namespace sixdof
