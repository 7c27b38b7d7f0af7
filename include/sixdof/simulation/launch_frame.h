#pragma once
// Launch-relative position: the trajectory in the local tangent plane of the launch point
// (the first sample), on the problem's Earth model, on the scalar T.
//
//   launch point   the first sample's Earth-fixed position p_E0, its local NED axes R_EN0
//                  (geodetic vertical on WGS-84, geocentric on the sphere: frame N of
//                  core/notation.h at launch) and its velocity azimuth A0 (relative to the
//                  Earth, clockwise from north; 0, north, when the first sample's
//                  horizontal speed is below 1e-6 m/s: a drop or a vertical launch, whose
//                  azimuth_deg column shows the direction of round-off); on a launcher
//                  (dynamics/launcher.h) the launcher's azimuth
//   north, east, up   the Earth-fixed displacement p_E - p_E0 in the launch point's local
//                  north/east/up axes: (n, e, -d) with (n, e, d) = R_EN0^T (p_E - p_E0) (m).
//                  Fixed to the Earth (it rotates with it); a point at the launch height
//                  a distance s away has up ~ -s^2 / (2 R): the plane leaves the surface
//   downrange, crossrange   (north, east) resolved along / to the right of the launch
//                  azimuth: n cos A0 + e sin A0 and -n sin A0 + e cos A0 (m)
//   ground range   the great-circle distance from the launch point's latitude/longitude to
//                  the current ones on the sphere of radius a (the semi-major axis):
//                  environment/great_circle.h, as study/metrics.h's range_m (m)
//
// Against the ellipsoidal geodesic s (and height h): hypot(north, east) = s (1 + h / rho) +
// O(s^3 / rho^2), with rho the radius of curvature along the path at launch.

#include "sixdof/dynamics/flight_condition.h"
#include "sixdof/dynamics/vehicle_model.h"
#include "sixdof/simulation/simulation_result.h"

namespace sixdof {

template <typename T>
struct LaunchPoint {
  Vec3<T> p_E;              ///< Earth-fixed position of the launch point (m)
  Mat3<T> R_EN;             ///< the launch point's local NED axes to Earth-fixed
  T latitude_rad;           ///< geodetic on WGS-84, geocentric on the sphere
  T longitude_rad;
  T azimuth_rad;            ///< A0: velocity azimuth relative to the Earth, from north
};

template <typename T>
struct LaunchRelativePosition {
  T north_m, east_m, up_m;  ///< in the launch point's tangent plane (local north/east/up)
  T downrange_m;            ///< along the launch azimuth
  T crossrange_m;           ///< to the right of the launch azimuth
  T ground_range_m;         ///< great circle on the sphere of radius a
};

/// The launch point of a flight whose first sample has this flight condition (kFull: with
/// latitude and longitude).
template <typename T>
LaunchPoint<T> CalcLaunchPoint(const FlightCondition<T>& first);

/// The launch point of a flight from its first sample.
template <typename T>
LaunchPoint<T> CalcLaunchPoint(const Model<T>& model, const TrajectorySample<T>& first);

/// The launch point of a simulated flight: its first sample (the initial state).
template <typename T>
LaunchPoint<T> CalcLaunchPoint(const Model<T>& model, const SimulationResult<T>& result) {
  return CalcLaunchPoint(model, result.samples.front());
}

/// Position relative to the launch point of a vehicle at Earth-fixed p_E, latitude and
/// longitude `geodetic` (as the Earth model computes them from p_E).
template <typename T>
LaunchRelativePosition<T> CalcLaunchRelative(const EarthModel& earth, const LaunchPoint<T>& launch,
                                             const Vec3<T>& p_E, const GeodeticPosition<T>& geodetic);

}  // namespace sixdof
