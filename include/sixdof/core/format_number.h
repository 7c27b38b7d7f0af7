#pragma once
// Shortest text that reads back as the same double (std::to_chars): deterministic and exact.

#include <string>

namespace sixdof {

std::string FormatNumber(double value);

/// Appends FormatNumber(value) to `out` (no temporary string: trajectory.csv's numbers).
void AppendNumber(double value, std::string* out);

}  // namespace sixdof
