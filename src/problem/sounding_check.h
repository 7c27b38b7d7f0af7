#pragma once
// Private to problem/: the checks of a sounding's levels in SI (SoundingSpec), shared by the
// file readers (which name the file's line and column) and the validator (which names the
// problem's key and element).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sixdof/problem/problem_spec.h"

namespace sixdof::internal {

/// The arrays of a SoundingSpec, in the order of their keys.
enum class SoundingArray {
  kHeight,
  kPressure,
  kTemperature,
  kVapourPressure,
  kWindHeight,
  kWindSpeed,
  kWindDirection,
};

/// The key of an array in [atmosphere.sounding] ("pressure_pa").
const char* SoundingArrayKey(SoundingArray array);

/// One problem: element `index` of `array` is not what `expected` says; `other` is the
/// element it was compared with (the level below), when there is one.
struct SoundingIssue {
  SoundingArray array;
  std::size_t index = 0;
  std::string expected;
  std::optional<std::size_t> other;
};

/// Lowest and highest geopotential height of a level (m').
inline constexpr double kSoundingMinHeightM = -5000.0;
inline constexpr double kSoundingMaxHeightM = 100000.0;

/// At most 20 issues: at least 2 levels, one pressure, temperature (and vapour pressure,
/// when any) per height and one speed and direction per wind height; every value finite;
/// heights within [kSoundingMinHeightM, kSoundingMaxHeightM] and strictly increasing (also
/// the wind heights); pressures > 0 and strictly decreasing with height; temperatures > 0 K;
/// vapour pressures >= 0 and below the pressure; wind speeds >= 0; directions in [0, 360].
std::vector<SoundingIssue> CheckSoundingLevels(const SoundingSpec& sounding);

}  // namespace sixdof::internal
