// FormatResolvedProblem: every key, defaults filled, exact round trip through ParseProblem;
// and problems/FORMAT.md's key tables are those the registry generates.

#include "sixdof/problem/write_problem.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "sixdof/core/error.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "support/format_page_check.h"
#include "support/reference.h"

namespace sixdof {
namespace {

constexpr const char* kMinimal =
    "[vehicle]\nmass_kg = 14.59\ninertia_x_kgm2 = 0.5\ninertia_y_kgm2 = 2\n"
    "inertia_z_kgm2 = 2\n[aero]\nreference_area_m2 = 0.01\n[termination]\ntime_s = 10\n";

/// The text between "[section]" and the next section header.
std::string SectionText(const std::string& text, std::string_view section) {
  const std::string header = "\n[" + std::string(section) + "]\n";
  const auto begin = text.find(header);
  if (begin == std::string::npos) return {};
  const auto end = text.find("\n[", begin + header.size());
  return text.substr(begin + header.size(),
                     end == std::string::npos ? std::string::npos : end - begin - header.size());
}

/// Parses the resolved text of `spec` and lists the keys that came back different.
std::vector<std::string_view> RoundTripDifferences(const ProblemSpec& spec) {
  const std::string text = FormatResolvedProblem(spec);
  try {
    return DifferingKeys(ParseProblem(text, "resolved.toml"), spec);
  } catch (const InputError& error) {
    ADD_FAILURE() << error.what() << "\nin:\n" << text;
    return {"(parse failed)"};
  }
}

std::string Join(const std::vector<std::string_view>& items) {
  std::string text;
  for (std::string_view item : items) text += std::string(item) + " ";
  return text;
}

// --- content -----------------------------------------------------------------------------

TEST(WriteProblem, EverySectionInSpecOrderWithEveryKey) {
  const ProblemSpec spec = ParseProblem(kMinimal, "cases/brick.toml");
  const std::string text = FormatResolvedProblem(spec);
  std::size_t previous = 0;
  for (std::string_view section : ProblemSections()) {
    const auto at = text.find("\n[" + std::string(section) + "]\n");
    if (at == std::string::npos) {
      // Left out only when every key of the section is optional and unset ([launcher]).
      for (const KeyInfo& key : ProblemKeys()) {
        if (key.Section() != section) continue;
        EXPECT_TRUE(key.optional && std::holds_alternative<std::monostate>(key.get(&spec)))
            << section << " left out although " << key.path << " is written";
      }
      continue;
    }
    EXPECT_GT(at, previous) << section;
    previous = at;
  }
  for (const KeyInfo& key : ProblemKeys()) {
    const std::string section = SectionText(text, key.Section());
    const bool written =
        section.find("\n" + std::string(key.Name()) + " = ") != std::string::npos ||
        section.starts_with(std::string(key.Name()) + " = ");
    // Optional keys are written only when set, input-only keys (a file read into the arrays
    // the copy holds: wind.file) never.
    EXPECT_EQ(written, !key.optional && key.get != nullptr) << key.path;
  }
}

TEST(WriteProblem, DefaultsAreFilledIn) {
  const std::string text = FormatResolvedProblem(ParseProblem(kMinimal, "cases/brick.toml"));
  EXPECT_NE(SectionText(text, "problem").find("name = \"brick\""), std::string::npos) << text;
  EXPECT_NE(SectionText(text, "earth").find("model = \"wgs84\""), std::string::npos) << text;
  EXPECT_NE(SectionText(text, "earth").find("rotation = true"), std::string::npos) << text;
  EXPECT_NE(SectionText(text, "earth").find("rotation_rate_radps = 7.292115e-05"),
            std::string::npos)
      << text;
  EXPECT_NE(SectionText(text, "vehicle").find("inertia_y_kgm2 = 2.0"), std::string::npos) << text;
  EXPECT_NE(SectionText(text, "wind").find("altitude_m = []"), std::string::npos) << text;
  EXPECT_NE(SectionText(text, "integrator").find("max_steps = 10000000"), std::string::npos)
      << text;
  EXPECT_NE(SectionText(text, "dynamics").find("orthogonality_iterations = 3"), std::string::npos)
      << text;
  EXPECT_NE(SectionText(text, "termination").find("time_s = 10.0"), std::string::npos) << text;
}

TEST(WriteProblem, OptionalKeysOnlyWhenSet) {
  ProblemSpec spec = ParseProblem(kMinimal, "case.toml");
  EXPECT_EQ(SectionText(FormatResolvedProblem(spec), "termination").find("altitude_m"),
            std::string::npos);
  spec.termination.altitude_m = 0.0;
  EXPECT_NE(SectionText(FormatResolvedProblem(spec), "termination").find("altitude_m = 0.0"),
            std::string::npos);
}

TEST(WriteProblem, ShortestRoundTripNumbers) {
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(2.0), "2.0");
  EXPECT_EQ(FormatDouble(-0.0), "-0.0");
  EXPECT_EQ(FormatDouble(1e-10), "1e-10");
  EXPECT_EQ(FormatDouble(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(FormatDouble(1e21), "1e+21");
  EXPECT_EQ(FormatDouble(6378137.0), "6378137.0");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatDouble(-std::numeric_limits<double>::infinity()), "-inf");
}

// --- round trip --------------------------------------------------------------------------

TEST(WriteProblem, RoundTripOfALoadedProblem) {
  const ProblemSpec spec =
      ParseProblem(kMinimal, "cases/brick.toml",
                   {"wind.model=table", "wind.altitude_m=[0, 1e3]", "earth.rotation=false"});
  EXPECT_EQ(Join(RoundTripDifferences(spec)), "");
}

/// Hard numbers for a text round trip.
const std::vector<double>& AwkwardDoubles() {
  static const std::vector<double> values = {0.1,
                                             1.0 / 3.0,
                                             -0.5,
                                             1e-300,
                                             5e-324,
                                             std::numeric_limits<double>::max(),
                                             std::ldexp(1.0, 60),
                                             123456789.123456789,
                                             -2.5e-7,
                                             6378137.0,
                                             1152921504606846976.0,
                                             std::numeric_limits<double>::quiet_NaN(),
                                             std::numeric_limits<double>::infinity(),
                                             -std::numeric_limits<double>::infinity(),
                                             2.2250738585072014e-308,
                                             0.30000000000000004};
  return values;
}

/// A spec in which every key has a value other than its default.
ProblemSpec EveryKeySet() {
  ProblemSpec spec;
  std::size_t i = 0;
  for (const KeyInfo& key : ProblemKeys()) {
    ++i;
    if (key.get == nullptr) continue;  // input only (wind.file): its file is read at loading
    const double number = AwkwardDoubles()[i % AwkwardDoubles().size()];
    const InputValue current = key.get(&spec);
    InputValue value;
    switch (key.rule.kind) {
      case ValueKind::kNumber: {
        // A value equal to the default would not show up as set: take another one.
        const auto* old = std::get_if<double>(&current);
        value = old != nullptr && *old == number
                    ? AwkwardDoubles()[(i + 1) % AwkwardDoubles().size()]
                    : number;
        break;
      }
      case ValueKind::kInteger:
        value = key.rule.integer_max == std::numeric_limits<std::int64_t>::max()
                    ? std::int64_t{std::numeric_limits<long>::max() - static_cast<long>(i)}
                    : std::int64_t{-7 - static_cast<int>(i)};
        break;
      case ValueKind::kBool: {
        const bool* old = std::get_if<bool>(&current);  // an optional bool may be unset
        value = old == nullptr || !*old;
        break;
      }
      case ValueKind::kString:
        value = key.rule.allowed.empty()
                    ? "quote \" backslash \\ tab \t newline \n unicode \u00e9 ctrl \x01 #"
                    : std::string(key.rule.allowed.back());
        break;
      default:
        value = AwkwardDoubles();
    }
    EXPECT_EQ(key.set(&spec, value), "") << key.path;
  }
  return spec;
}

TEST(WriteProblem, RoundTripWithEveryKeySet) {
  const ProblemSpec spec = EveryKeySet();
  // Every key is exercised (except strings with a single allowed value and input-only keys).
  std::size_t single_valued = 0;
  for (const KeyInfo& key : ProblemKeys()) {
    single_valued += key.rule.allowed.size() == 1 || key.get == nullptr ? 1 : 0;
  }
  EXPECT_EQ(DifferingKeys(spec, ProblemSpec()).size(), ProblemKeys().size() - single_valued);
  EXPECT_EQ(Join(RoundTripDifferences(spec)), "");
}

TEST(WriteProblem, RoundTripOfRandomDoubles) {
  std::mt19937_64 random(20240611);
  const std::vector<std::string_view> paths = NumericScalarPaths();
  for (int round = 0; round < 100; ++round) {
    ProblemSpec spec = EveryKeySet();
    for (std::string_view path : paths) {
      const KeyInfo& key = *FindKey(path);
      if (key.rule.kind != ValueKind::kNumber) continue;
      // Half raw bit patterns (any exponent), half ordinary magnitudes.
      const double value = round % 2 == 0
                               ? std::bit_cast<double>(random())
                               : std::ldexp(static_cast<double>(random() >> 11), round % 80 - 60);
      SetScalar(spec, path, value);
    }
    const std::vector<std::string_view> differing = RoundTripDifferences(spec);
    ASSERT_TRUE(differing.empty()) << "round " << round << ": " << Join(differing);
  }
}

TEST(WriteProblem, OddSourceFileNameStaysAComment) {
  ProblemSpec spec = ParseProblem(kMinimal, "case.toml");
  spec.source_file = "two\nlines [vehicle].toml";
  EXPECT_EQ(Join(RoundTripDifferences(spec)), "");
}

// --- documentation -----------------------------------------------------------------------

TEST(FormatPage, ProblemFile) {
  EXPECT_TRUE(testing::FormatPageMatches("problems/FORMAT.md", ProblemSchema()));
}

}  // namespace
}  // namespace sixdof
