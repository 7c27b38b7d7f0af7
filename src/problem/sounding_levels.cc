// A sounding as written in its file -> SoundingSpec (SI), with the humidity's checks here and
// the levels' checks of sounding_check.h, every issue at the file's line and column.

#include "problem/sounding_levels.h"

#include <cmath>
#include <utility>

#include "problem/sounding_check.h"
#include "sixdof/core/error.h"
#include "sixdof/core/format_number.h"
#include "sixdof/environment/sounding.h"

namespace sixdof::internal {
namespace {

constexpr std::size_t kMaxIssues = 20;

/// The file's column of a checked array, and the level of its element.
struct Cell {
  SoundingColumn column;
  std::size_t level;
};

class Converter {
 public:
  explicit Converter(const RawSounding& raw) : raw_(raw) {}

  SoundingSpec Run() {
    if (raw_.levels.size() < 2) {
      throw InputError(InputIssue{
          raw_.file, "sounding", raw_.lines.empty() ? 0 : raw_.lines.front(),
          std::to_string(raw_.levels.size()) + (raw_.levels.size() == 1 ? " level" : " levels"),
          "at least 2 levels (rows with a height, a pressure and a temperature)"});
    }
    for (std::size_t i = 0; i < raw_.levels.size(); ++i) AddLevel(i);
    if (!issues_.empty()) throw InputError(std::move(issues_));
    for (const SoundingIssue& issue : CheckSoundingLevels(s_)) {
      const Cell cell = CellOf(issue.array, issue.index);
      std::string expected = issue.expected;
      if (issue.other) {
        const Cell other = CellOf(issue.array, *issue.other);
        expected += " (line " + std::to_string(raw_.lines[other.level]) + ": " +
                    ValueText(other) + ")";
      }
      Add(cell.level, cell.column, std::move(expected));
    }
    if (!issues_.empty()) throw InputError(std::move(issues_));
    return std::move(s_);
  }

 private:
  double Written(std::size_t level, SoundingColumn column) const {
    return raw_.levels[level][column];
  }
  std::string ValueText(const Cell& cell) const {
    return FormatNumber(Written(cell.level, cell.column));
  }

  void Add(std::size_t level, SoundingColumn column, std::string expected) {
    if (issues_.size() >= kMaxIssues) return;
    issues_.push_back({raw_.file, raw_.keys[column], raw_.lines[level], ValueText({column, level}),
                       std::move(expected)});
  }

  Cell CellOf(SoundingArray array, std::size_t index) const {
    switch (array) {
      case SoundingArray::kHeight: return {kHeightColumn, index};
      case SoundingArray::kPressure: return {kPressureColumn, index};
      case SoundingArray::kTemperature: return {kTemperatureColumn, index};
      case SoundingArray::kVapourPressure: return {kHumidityColumn, index};
      case SoundingArray::kWindHeight: return {kHeightColumn, wind_levels_[index]};
      case SoundingArray::kWindSpeed: return {kWindSpeedColumn, wind_levels_[index]};
      case SoundingArray::kWindDirection: break;
    }
    return {kWindDirectionColumn, wind_levels_[index]};
  }

  /// The vapour pressure of a level (0: dry, or not given), its humidity checked.
  double VapourPressure(std::size_t i, double temperature_k) {
    const double x = Written(i, kHumidityColumn);
    if (std::isnan(x)) return 0.0;
    if (raw_.humidity == Humidity::kRelative) {
      if (x >= 0.0 && x <= 100.0) return VapourPressureFromRelativeHumidityPa(x, temperature_k);
      Add(i, kHumidityColumn, "a relative humidity from 0 to 100 %");
      return 0.0;
    }
    const double dew_point_k = x + raw_.dew_point_to_k;
    if (!(dew_point_k > 0.0)) {
      Add(i, kHumidityColumn, "a dew point above absolute zero (> 0 K)");
    } else if (dew_point_k > temperature_k) {
      Add(i, kHumidityColumn,
          "a dew point at most the temperature (" + FormatNumber(Written(i, kTemperatureColumn)) +
              " on this line)");
    } else {
      return VapourPressureFromDewPointPa(dew_point_k);
    }
    return 0.0;
  }

  void AddLevel(std::size_t i) {
    const double h = Written(i, kHeightColumn);
    const double geopotential = raw_.geometric_height ? GeopotentialFromGeometricM(h) : h;
    const double t = Written(i, kTemperatureColumn) + raw_.temperature_to_k;
    s_.geopotential_height_m.push_back(geopotential);
    s_.pressure_pa.push_back(Written(i, kPressureColumn) * raw_.pressure_to_pa);
    s_.temperature_k.push_back(t);
    if (raw_.humidity != Humidity::kNone) s_.vapour_pressure_pa.push_back(VapourPressure(i, t));
    const double speed = Written(i, kWindSpeedColumn);
    const double direction = Written(i, kWindDirectionColumn);
    if (raw_.keys[kWindSpeedColumn].empty() || std::isnan(speed) || std::isnan(direction)) return;
    s_.wind_geopotential_height_m.push_back(geopotential);
    s_.wind_speed_mps.push_back(speed * raw_.wind_speed_to_mps);
    s_.wind_direction_deg.push_back(direction);
    wind_levels_.push_back(i);
  }

  const RawSounding& raw_;
  SoundingSpec s_;
  std::vector<std::size_t> wind_levels_;  ///< the level of each wind
  std::vector<InputIssue> issues_;
};

}  // namespace

SoundingSpec FinishRawSounding(const RawSounding& raw) { return Converter(raw).Run(); }

}  // namespace sixdof::internal
