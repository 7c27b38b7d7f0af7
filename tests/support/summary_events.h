#pragma once
// Reading summary.json's "events" array in the CLI tests of powered and staged flights.

#include <cmath>
#include <string>

namespace sixdof::testing {

/// The "time_s" of the events array's entry named `name` (NaN when absent).
inline double EventTime(const std::string& summary, const std::string& name) {
  const std::size_t at = summary.find("\"name\": \"" + name + "\"", summary.find("\"events\": ["));
  if (at == std::string::npos) return NAN;
  const std::size_t time = summary.find("\"time_s\":", at);
  return std::stod(summary.substr(summary.find(':', time) + 1));
}

}  // namespace sixdof::testing
