// The checks of a problem's weather input (issue #14 item 5), called by CheckLimits: the
// sounding's levels (inline, or built in code; a file's were checked with its lines when it
// was read), the models that need a sounding, and the sounding's range.

#include <string>

#include "problem/sounding_check.h"
#include "problem/validate_limits.h"
#include "sixdof/environment/sounding.h"
#include "sixdof/environment/us1976.h"
#include "sixdof/input/value_text.h"

namespace sixdof::internal {
namespace {

constexpr std::string_view kSoundingPrefix = "atmosphere.sounding.";

const std::vector<double>& ArrayOf(const SoundingSpec& s, SoundingArray a) {
  switch (a) {
    case SoundingArray::kHeight: return s.geopotential_height_m;
    case SoundingArray::kPressure: return s.pressure_pa;
    case SoundingArray::kTemperature: return s.temperature_k;
    case SoundingArray::kVapourPressure: return s.vapour_pressure_pa;
    case SoundingArray::kWindHeight: return s.wind_geopotential_height_m;
    case SoundingArray::kWindSpeed: return s.wind_speed_mps;
    case SoundingArray::kWindDirection: break;
  }
  return s.wind_direction_deg;
}

std::string ElementText(const std::vector<double>& v, std::size_t i) {
  return i < v.size() ? FormatDouble(v[i]) : "";
}

void CheckLevels(const SoundingSpec& s, const FailFunction& fail) {
  for (const SoundingIssue& issue : CheckSoundingLevels(s)) {
    const std::vector<double>& v = ArrayOf(s, issue.array);
    std::string expected = issue.expected;
    if (issue.index < v.size()) expected += "; element " + std::to_string(issue.index);
    if (issue.other) {
      expected += " (element " + std::to_string(*issue.other) + ": " +
                  ElementText(v, *issue.other) + ")";
    }
    fail(std::string(kSoundingPrefix) + SoundingArrayKey(issue.array), ElementText(v, issue.index),
         std::move(expected));
  }
}

}  // namespace

void CheckWeather(const ProblemSpec& spec, const FailFunction& fail) {
  const AtmosphereSpec& a = spec.atmosphere;
  if (a.model == "sounding" && !a.sounding) {
    fail("atmosphere.model", QuoteTomlString(a.model),
         "an [atmosphere.sounding] table (file = \"<path>\" or inline levels) for "
         "atmosphere.model = \"sounding\"");
  }
  if (a.sounding && a.model != "sounding") {
    fail("atmosphere.sounding", "[atmosphere.sounding]",
         "no sounding with atmosphere.model = \"" + a.model +
             "\" (set atmosphere.model = \"sounding\" to use it)");
  }
  if (a.sounding) CheckLevels(*a.sounding, fail);
  if (spec.wind.model == "sounding" &&
      (a.model != "sounding" || !a.sounding || a.sounding->wind_speed_mps.empty())) {
    fail("wind.model", QuoteTomlString(spec.wind.model),
         "atmosphere.model = \"sounding\" with winds in [atmosphere.sounding] (wind_speed_mps "
         "and wind_direction_deg at one level at least) for wind.model = \"sounding\"");
  }
}

std::optional<std::pair<double, double>> SoundingRangeM(const ProblemSpec& spec) {
  const auto& s = spec.atmosphere.sounding;
  if (spec.atmosphere.model != "sounding" || !s || s->geopotential_height_m.size() < 2 ||
      !CheckSoundingLevels(*s).empty()) {
    return std::nullopt;
  }
  return std::pair{GeometricFromGeopotentialM(s->geopotential_height_m.front()),
                   kUs1976MaxAltitudeM};
}

}  // namespace sixdof::internal
