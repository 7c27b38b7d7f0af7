#pragma once
// Earth models: the report's sphere with inverse-square gravity (eq 1: g = g0 R_E^2 / r^2),
// and the WGS-84 ellipsoid with J2 gravitation; rotation at omega_E about the polar z axis
// or none. Positions are in the Earth-centred frames I or E of core/notation.h; the gravity
// model is axisymmetric about z, so the same formula serves in I and in E.

#include "sixdof/core/eigen_types.h"

namespace sixdof {

enum class EarthShape { kWgs84, kSphere };
enum class GravityModel { kJ2, kInverseSquare, kNone };

/// Latitude, longitude, height. Latitude is geodetic on the ellipsoid and geocentric on the
/// sphere (on the sphere both coincide). Height above the reference surface.
template <typename T>
struct GeodeticPosition {
  T latitude_rad;
  T longitude_rad;
  T altitude_m;
};

struct EarthModel {
  EarthShape shape = EarthShape::kWgs84;
  GravityModel gravity = GravityModel::kJ2;
  double rotation_rate_radps = 7.292115e-5;  ///< omega_E; 0 for a non-rotating Earth
  double gm_m3ps2 = 3.986004418e14;
  double semi_major_axis_m = 6378137.0;       ///< a (equatorial radius); the sphere's R_E
  double flattening = 1.0 / 298.257223563;    ///< 0 on the sphere
  double j2 = 1.082629821313e-3;
  /// Time at which the inertial and Earth-fixed frames coincide (the report: at launch).
  double epoch_time_s = 0.0;

  /// The report's sphere: radius R_E, GM = g0 R_E^2, inverse-square gravity.
  static EarthModel Sphere(double radius_m, double gm_m3ps2, double rotation_rate_radps);
  /// WGS-84 with J2 gravitation (NESC constants).
  static EarthModel Wgs84(double rotation_rate_radps);

  double EccentricitySquared() const { return flattening * (2.0 - flattening); }
  double SemiMinorAxis() const { return semi_major_axis_m * (1.0 - flattening); }

  /// Gravitational acceleration (no centrifugal part) at position p (Earth-centred, z polar):
  ///   inverse square: -GM p / r^3
  ///   J2: g_x,y = -(GM x,y / r^3)[1 + 1.5 J2 (a/r)^2 (1 - 5 z^2/r^2)],
  ///       g_z   = -(GM z / r^3)[1 + 1.5 J2 (a/r)^2 (3 - 5 z^2/r^2)].
  template <typename T>
  Vec3<T> CalcGravity(const Vec3<T>& p) const;

  /// Geodetic position from Earth-fixed coordinates (Bowring's iteration, 2 passes, which is
  /// at round-off for heights below 10 000 km; geocentric on the sphere).
  template <typename T>
  GeodeticPosition<T> CalcGeodetic(const Vec3<T>& p_E) const {
    return CalcLocalVertical(p_E).position;
  }

  /// The geodetic position together with R_EN (local NED to Earth-fixed), computed from the
  /// same sines and cosines (no trigonometric calls in the iteration).
  template <typename T>
  struct LocalVertical {
    GeodeticPosition<T> position;
    Mat3<T> R_EN;
  };
  /// How much of the local vertical to compute: each consumer gets the accuracy it needs.
  enum class VerticalDetail {
    /// The height only (latitude and longitude left at 0, R_EN at zero): one Bowring pass.
    /// Its latitude is off by up to 1e-11 rad at 100 km (4e-9 at 3000 km), but the height
    /// depends on the latitude error only to second order, so the height is at round-off
    /// (within 4e-9 m of two passes' below 1000 km; earth_test.cc). The equations of motion
    /// without wind need nothing else.
    kHeight,
    /// The height and R_EN (two passes: the latitude at round-off); no trigonometric calls.
    kAxes,
    /// Everything: also latitude and longitude (two atan2 calls).
    kAll,
  };
  template <typename T>
  LocalVertical<T> CalcLocalVertical(const Vec3<T>& p_E,
                                     VerticalDetail detail = VerticalDetail::kAll) const;

  /// Earth-fixed coordinates from a geodetic position.
  template <typename T>
  Vec3<T> CalcEarthFixed(const GeodeticPosition<T>& g) const;

  /// R_EN: local North-East-Down axes to Earth-fixed axes at the given latitude/longitude.
  template <typename T>
  static Mat3<T> CalcR_EN(const T& latitude_rad, const T& longitude_rad);

  /// R_IE at time t (s): Earth-fixed to inertial, a rotation by omega_E (t - epoch) about z.
  template <typename T>
  Mat3<T> CalcR_IE(const T& time_s) const;

  /// omega_E as a vector (identical in I and E).
  Eigen::Vector3d RotationVector() const { return Eigen::Vector3d(0.0, 0.0, rotation_rate_radps); }
};

}  // namespace sixdof
