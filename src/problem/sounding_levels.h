#pragma once
// Private to the sounding readers: a sounding as its file writes it (values in the file's
// units, per level its line), converted to SI and checked by one function for both formats.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/problem/problem_spec.h"

namespace sixdof::internal {

/// The quantities of a level, in this order.
enum SoundingColumn {
  kHeightColumn,
  kPressureColumn,
  kTemperatureColumn,
  kHumidityColumn,
  kWindSpeedColumn,
  kWindDirectionColumn,
  kSoundingColumnCount,
};

enum class Humidity { kNone, kDewPoint, kRelative };

struct RawSounding {
  std::string file;  ///< for messages, as the user named it
  /// Each quantity's message key ("sounding column TEMP"); "" when the file has none.
  std::array<std::string, kSoundingColumnCount> keys;
  bool geometric_height = false;    ///< heights above the surface, not geopotential
  double pressure_to_pa = 1.0;      ///< 100 for hPa
  double temperature_to_k = 0.0;    ///< added to temperatures (273.15 for C)
  double dew_point_to_k = 0.0;      ///< added to dew points
  Humidity humidity = Humidity::kNone;
  double wind_speed_to_mps = 1.0;   ///< 1852/3600 for knots
  /// Per level its quantities as written (NaN: not given) and its 1-based line.
  std::vector<std::array<double, kSoundingColumnCount>> levels;
  std::vector<int> lines;
};

/// Converts to SI and checks (issues with the file, the level's line, the column's key and
/// the value as written). Throws InputError.
SoundingSpec FinishRawSounding(const RawSounding& raw);

/// The sounding in a University of Wyoming TEXT:LIST text (sounding_wyoming.cc).
RawSounding ParseWyomingSounding(const std::vector<std::string_view>& lines,
                                 const std::string& file);

/// Whether a line starts with the TEXT:LIST column titles "PRES HGHT".
bool IsWyomingHeader(std::string_view line);

}  // namespace sixdof::internal
