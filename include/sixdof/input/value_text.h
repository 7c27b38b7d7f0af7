#pragma once
// TOML text of values, as the resolved copies and the messages write them.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace sixdof {

/// TOML text of a double that parses back to the identical value: shortest round-trip
/// digits (std::to_chars), always a TOML float ("2.0", "1e-10", "nan", "-inf").
std::string FormatDouble(double value);

/// TOML basic string with the necessary escapes: "a \"b\"\n" -> "\"a \\\"b\\\"\\n\"".
std::string QuoteTomlString(std::string_view text);

/// The parts joined: Concat({"[", prefix, path, "]"}). (Also sidesteps a false -Wrestrict of
/// GCC 12 on "literal" + std::string temporaries.)
std::string Concat(std::initializer_list<std::string_view> parts);

/// `text` without leading and trailing blanks, tabs and line breaks.
std::string_view TrimBlanks(std::string_view text);

/// "# text\n": a TOML comment line, with line breaks of the text made harmless.
std::string FormatCommentLine(std::string_view text);

/// "[0.0, 1.5]": FormatDouble of each value, on one line.
std::string FormatDoubleList(const std::vector<double>& values);

}  // namespace sixdof
