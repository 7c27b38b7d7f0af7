#pragma once
// Horizontal wind relative to the Earth as a function of altitude (the report's V_W(h),
// A_W(h), eq 16; winds have no vertical component). Stored as north and east components
// (the direction the air moves toward) or, as the report does, as speed and "from" azimuth,
// each tabulated in altitude and interpolated separately with the report's linear
// inter/extrapolation (the two give different winds between breakpoints when the azimuth
// turns). A constant wind is a table with one value everywhere. A sounding's winds
// (problem wind.model = "sounding") are north/east tables that hold their end values outside
// the breakpoints instead (no extrapolation above a balloon's last wind).

#include "sixdof/core/eigen_types.h"
#include "sixdof/math/linear_table_1d.h"

namespace sixdof {

struct WindModel {
  /// true: `first` is the speed (m/s) and `second` the from-azimuth (rad) of the report;
  /// false: `first` is the north and `second` the east component (m/s).
  bool speed_azimuth = false;
  LinearTable1D first;  ///< empty: no wind
  LinearTable1D second;
  /// true: outside the breakpoints the end values are held; false: linear extrapolation.
  bool hold_outside = false;

  /// Constant wind of `speed` blowing FROM `from_azimuth` (clockwise from north).
  static WindModel FromSpeedAndAzimuth(double speed_mps, double from_azimuth_rad);
  static WindModel Constant(double north_mps, double east_mps);

  bool empty() const { return first.empty(); }

  /// Wind velocity in local NED axes (down component zero).
  template <typename T>
  Vec3<T> CalcVelocityNed(const T& altitude_m) const;
};

}  // namespace sixdof
