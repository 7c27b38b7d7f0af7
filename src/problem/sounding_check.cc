#include "problem/sounding_check.h"

#include <algorithm>
#include <cmath>

#include "sixdof/input/value_text.h"

namespace sixdof::internal {
namespace {

constexpr std::size_t kMaxIssues = 20;

class Checker {
 public:
  explicit Checker(const SoundingSpec& s) : s_(s) {}

  std::vector<SoundingIssue> Run() {
    const std::size_t n = s_.geopotential_height_m.size();
    if (n < 2) {
      Add(SoundingArray::kHeight, 0, "at least 2 levels; found " + std::to_string(n));
      return std::move(issues_);
    }
    bool sized = Sized(SoundingArray::kPressure, n, "one pressure per level");
    sized = Sized(SoundingArray::kTemperature, n, "one temperature per level") && sized;
    if (!s_.vapour_pressure_pa.empty()) {
      sized = Sized(SoundingArray::kVapourPressure, n,
                    "one vapour pressure per level (or none: dry air)") && sized;
    }
    const std::size_t winds = s_.wind_geopotential_height_m.size();
    bool wind_sized = Sized(SoundingArray::kWindSpeed, winds, "one wind speed per wind height");
    wind_sized = Sized(SoundingArray::kWindDirection, winds, "one direction per wind height") &&
                 wind_sized;
    if (sized) CheckLevels();
    if (wind_sized) CheckWinds();
    return std::move(issues_);
  }

 private:
  const std::vector<double>& Of(SoundingArray a) const {
    switch (a) {
      case SoundingArray::kHeight: return s_.geopotential_height_m;
      case SoundingArray::kPressure: return s_.pressure_pa;
      case SoundingArray::kTemperature: return s_.temperature_k;
      case SoundingArray::kVapourPressure: return s_.vapour_pressure_pa;
      case SoundingArray::kWindHeight: return s_.wind_geopotential_height_m;
      case SoundingArray::kWindSpeed: return s_.wind_speed_mps;
      case SoundingArray::kWindDirection: break;
    }
    return s_.wind_direction_deg;
  }

  void Add(SoundingArray a, std::size_t i, std::string expected,
           std::optional<std::size_t> other = std::nullopt) {
    if (issues_.size() < kMaxIssues) issues_.push_back({a, i, std::move(expected), other});
  }

  bool Sized(SoundingArray a, std::size_t n, const std::string& what) {
    const std::size_t size = Of(a).size();
    if (size == n) return true;
    Add(a, std::min(size, n), what + " (" + std::to_string(n) + "); found " + std::to_string(size));
    return false;
  }

  /// Finite values; `ok` for each; false when any was not finite (no further checks).
  template <class Ok>
  bool Each(SoundingArray a, const std::string& expected, Ok ok) {
    bool finite = true;
    const std::vector<double>& v = Of(a);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        Add(a, i, "a finite number");
        finite = false;
      } else if (!ok(i, v[i])) {
        Add(a, i, expected);
      }
    }
    return finite;
  }

  /// Strictly increasing (`sign` +1) or decreasing (-1) from one element to the next.
  void Monotone(SoundingArray a, double sign, const std::string& expected) {
    const std::vector<double>& v = Of(a);
    for (std::size_t i = 1; i < v.size(); ++i) {
      if (!(sign * (v[i] - v[i - 1]) > 0.0)) Add(a, i, expected, i - 1);
    }
  }

  /// Heights within the range, strictly increasing.
  void CheckHeights(SoundingArray a, const std::string& increasing) {
    const std::string range = "a geopotential height from " + FormatDouble(kSoundingMinHeightM) +
                              " to " + FormatDouble(kSoundingMaxHeightM) + " m";
    const auto in_range = [](std::size_t, double h) {
      return h >= kSoundingMinHeightM && h <= kSoundingMaxHeightM;
    };
    if (Each(a, range, in_range)) Monotone(a, 1.0, increasing);
  }

  void CheckLevels() {
    CheckHeights(SoundingArray::kHeight, "a height above the level before");
    if (Each(SoundingArray::kPressure, "a pressure > 0", [](std::size_t, double p) { return p > 0.0; })) {
      Monotone(SoundingArray::kPressure, -1.0,
               "a pressure below the level before's (pressure falls with height)");
    }
    Each(SoundingArray::kTemperature, "a temperature above absolute zero (> 0 K)",
         [](std::size_t, double t) { return t > 0.0; });
    Each(SoundingArray::kVapourPressure, "a vapour pressure >= 0 and below the level's pressure",
         [&](std::size_t i, double e) { return e >= 0.0 && !(e >= s_.pressure_pa[i]); });
  }

  void CheckWinds() {
    CheckHeights(SoundingArray::kWindHeight, "a height above the wind level before");
    Each(SoundingArray::kWindSpeed, "a wind speed >= 0", [](std::size_t, double v) { return v >= 0.0; });
    Each(SoundingArray::kWindDirection,
         "a direction from 0 to 360 deg (from which the wind blows, clockwise from north)",
         [](std::size_t, double a) { return a >= 0.0 && a <= 360.0; });
  }

  const SoundingSpec& s_;
  std::vector<SoundingIssue> issues_;
};

}  // namespace

const char* SoundingArrayKey(SoundingArray array) {
  switch (array) {
    case SoundingArray::kHeight: return "geopotential_height_m";
    case SoundingArray::kPressure: return "pressure_pa";
    case SoundingArray::kTemperature: return "temperature_k";
    case SoundingArray::kVapourPressure: return "vapour_pressure_pa";
    case SoundingArray::kWindHeight: return "wind_geopotential_height_m";
    case SoundingArray::kWindSpeed: return "wind_speed_mps";
    case SoundingArray::kWindDirection: break;
  }
  return "wind_direction_deg";
}

std::vector<SoundingIssue> CheckSoundingLevels(const SoundingSpec& sounding) {
  return Checker(sounding).Run();
}

}  // namespace sixdof::internal
