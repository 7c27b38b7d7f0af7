#include "sixdof/core/format_number.h"

// Dragonbox's shortest decimal (fmt, header-only in this translation unit: Debian libfmt-dev;
// nothing for a user of the library to link or find). Its full cache table: 100 instead of
// 160 instructions per number. Issue #16 item 1: trajectory.csv's numbers were half the
// instructions of `sixdof run problems/nesc/atmos_09.toml`.
#define FMT_HEADER_ONLY 1
#define FMT_USE_FULL_CACHE_DRAGONBOX 1
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace sixdof {
namespace {

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

void WritePair(char* p, std::uint32_t v) { std::memcpy(p, kDigitPairs + 2 * v, 2); }

/// The 8 digits of v < 10^8, leading zeros included, at p.
void WriteEightDigits(char* p, std::uint32_t v) {
  const std::uint32_t high = v / 10000;
  const std::uint32_t low = v % 10000;
  WritePair(p, high / 100);
  WritePair(p + 2, high % 100);
  WritePair(p + 4, low / 100);
  WritePair(p + 6, low % 100);
}

/// Writes the decimal digits of `v` so that they end just before `end`; returns their count.
/// Eight digits at a time in 32-bit arithmetic, then pairs.
int WriteDigitsBefore(std::uint64_t v, char* end) {
  char* p = end;
  while (v >= 100000000) {
    const std::uint64_t q = v / 100000000;
    p -= 8;
    WriteEightDigits(p, static_cast<std::uint32_t>(v - q * 100000000));
    v = q;
  }
  auto w = static_cast<std::uint32_t>(v);
  while (w >= 100) {
    const std::uint32_t q = w / 100;
    p -= 2;
    WritePair(p, w - q * 100);
    w = q;
  }
  if (w >= 10) {
    p -= 2;
    WritePair(p, w);
  } else {
    *--p = static_cast<char>('0' + w);
  }
  return static_cast<int>(end - p);
}

/// std::to_chars(first, last, value) for a finite, nonzero value, byte for byte: the shortest
/// digits that read back as `value` (Dragonbox and Ryu agree on them, ties to even), written
/// fixed or scientific, whichever is shorter (fixed on a tie), the exponent with at least two
/// digits. A fixed integer from 2^53 up, where the standard asks for the exact digits rather
/// than the shortest ones followed by zeros, is left to std::to_chars. `buffer`: 64 chars
/// (the fixed-size copies below write up to 51).
std::string_view FormatFinite(double value, char* buffer) {
  const double magnitude = std::fabs(value);
  const auto decimal = fmt::detail::dragonbox::to_decimal(magnitude);
  char digit_storage[48];
  char* const digits_end = digit_storage + 24;
  const int n = WriteDigitsBefore(decimal.significand, digits_end);
  const char* const digits = digits_end - n;
  const int e = decimal.exponent;  // |value| = digits x 10^e
  const int scientific_exponent = n - 1 + e;
  const int scientific_length =
      n + (n > 1 ? 1 : 0) + 2 + (std::abs(scientific_exponent) >= 100 ? 3 : 2);
  const int fixed_length = e >= 0 ? n + e : (n + e > 0 ? n + 1 : 2 - e);
  char* p = buffer;
  if (value < 0) *p++ = '-';
  if (fixed_length <= scientific_length) {  // then e <= 5 and 0.0...0 has at most 21 zeros
    if (e >= 0) {
      if (magnitude >= 9007199254740992.0) {  // 2^53
        const auto result = std::to_chars(buffer, buffer + 64, value);
        return std::string_view(buffer, static_cast<std::size_t>(result.ptr - buffer));
      }
      std::memcpy(p, digits, 24);
      p += n;
      std::memset(p, '0', 8);
      p += e;
    } else if (n + e > 0) {
      std::memcpy(p, digits, 24);
      p += n + e;
      *p++ = '.';
      std::memcpy(p, digits + n + e, 24);
      p += -e;
    } else {
      *p++ = '0';
      *p++ = '.';
      std::memset(p, '0', 24);
      p += -e - n;
      std::memcpy(p, digits, 24);
      p += n;
    }
  } else {
    *p++ = digits[0];
    if (n > 1) {
      *p++ = '.';
      std::memcpy(p, digits + 1, 24);
      p += n - 1;
    }
    *p++ = 'e';
    int x = scientific_exponent;
    *p++ = x < 0 ? '-' : '+';
    if (x < 0) x = -x;
    if (x >= 100) {
      *p++ = static_cast<char>('0' + x / 100);
      x %= 100;
    }
    std::memcpy(p, kDigitPairs + 2 * x, 2);
    p += 2;
  }
  return std::string_view(buffer, static_cast<std::size_t>(p - buffer));
}

/// The text of `value` in `buffer` (64 chars).
std::string_view Format(double value, char* buffer) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) return "0";  // also folds -0
  return FormatFinite(value, buffer);
}

}  // namespace

std::string FormatNumber(double value) {
  char buffer[64];
  return std::string(Format(value, buffer));
}

void AppendNumber(double value, std::string* out) {
  char buffer[64];
  out->append(Format(value, buffer));
}

}  // namespace sixdof
