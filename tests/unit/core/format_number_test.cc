// FormatNumber against std::to_chars (the reference it must match byte for byte: every result
// file's numbers, the regression fingerprints): random bit patterns over the whole range,
// short decimals (the numbers people type), integers, halves and thousandths, both sides of
// every power of two and ten, the extremes and the fixed/scientific boundary.

#include "sixdof/core/format_number.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

namespace sixdof {
namespace {

std::string Reference(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Counts the finite, nonzero values whose text differs from std::to_chars' (and prints the
/// first few); zero and non-finite values have their own spelling (FormatsSpecialValues).
class Comparison {
 public:
  void Check(double value) {
    if (!std::isfinite(value) || value == 0.0) return;
    ++checked_;
    const std::string expected = Reference(value);
    const std::string actual = FormatNumber(value);
    if (actual != expected && ++mismatches_ <= 10) {
      ADD_FAILURE() << "bits " << std::hexfloat << value << ": std::to_chars '" << expected
                    << "', FormatNumber '" << actual << "'";
    }
  }
  long checked() const { return checked_; }
  long mismatches() const { return mismatches_; }

 private:
  long checked_ = 0;
  long mismatches_ = 0;
};

TEST(FormatNumber, MatchesToCharsOnRandomBitPatterns) {
  Comparison comparison;
  std::mt19937_64 random(20261225);
  for (int i = 0; i < 400000; ++i) {
    const std::uint64_t bits = random();
    double value;
    std::memcpy(&value, &bits, sizeof value);
    comparison.Check(value);
  }
  EXPECT_GT(comparison.checked(), 390000);
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatNumber, MatchesToCharsOnShortDecimals) {
  Comparison comparison;
  std::mt19937_64 random(7);
  std::uniform_int_distribution<int> digit_count(1, 17);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t modulus = 1;
    for (int k = digit_count(random); k > 0; --k) modulus *= 10;
    char text[64];
    std::snprintf(text, sizeof text, "%llue%d",
                  static_cast<unsigned long long>(random() % modulus), exponent(random));
    const double value = std::strtod(text, nullptr);
    comparison.Check(value);
    comparison.Check(-value);
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatNumber, MatchesToCharsOnIntegersAndSimpleFractions) {
  Comparison comparison;
  for (long i = -300000; i <= 300000; ++i) {
    const double x = static_cast<double>(i);
    comparison.Check(x);
    comparison.Check(x * 0.5);
    comparison.Check(x * 1e-3);
    comparison.Check(x * 1e5);  // 1e+05 against 100000: the fixed/scientific choice
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatNumber, MatchesToCharsAroundPowersAndAtTheExtremes) {
  Comparison comparison;
  const auto check_neighbourhood = [&](double x) {
    comparison.Check(x);
    comparison.Check(std::nextafter(x, 0.0));
    comparison.Check(std::nextafter(x, INFINITY));
    comparison.Check(-x);
  };
  for (int k = -1074; k <= 1023; ++k) check_neighbourhood(std::ldexp(1.0, k));
  for (int k = -323; k <= 308; ++k) {
    check_neighbourhood(std::strtod(("1e" + std::to_string(k)).c_str(), nullptr));
  }
  for (double x : {DBL_MAX, DBL_MIN, DBL_TRUE_MIN, 9007199254740992.0, 9007199254740994.0,
                   1152921504606846976.0, 123456789012345678.0, 1e21, 1e22, 1e23}) {
    check_neighbourhood(x);
  }
  EXPECT_EQ(comparison.mismatches(), 0);
}

TEST(FormatNumber, FormatsSpecialValues) {
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(NAN), "nan");
  EXPECT_EQ(FormatNumber(INFINITY), "inf");
  EXPECT_EQ(FormatNumber(-INFINITY), "-inf");
  EXPECT_EQ(FormatNumber(30.0), "30");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(100000.0), "1e+05");
  EXPECT_EQ(FormatNumber(-1.5e-7), "-1.5e-07");
  EXPECT_EQ(FormatNumber(1e100), "1e+100");
  std::string out = "x=";
  AppendNumber(2.5, &out);
  EXPECT_EQ(out, "x=2.5");
}

}  // namespace
}  // namespace sixdof
