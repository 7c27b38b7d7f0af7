#include "sixdof/simulation/launch_frame.h"

#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/environment/great_circle.h"

namespace sixdof {
namespace {

/// Below this horizontal speed (m/s) the launch is vertical (or a drop) and its azimuth 0:
/// the Earth-relative velocity is the inertial one less omega_E x r, so a launch with no
/// horizontal speed has ~1e-13 m/s of round-off in a direction of its own (206 deg for the
/// demo launched vertically), which would turn downrange and crossrange arbitrarily.
constexpr double kMinLaunchHorizontalSpeed = 1e-6;

}  // namespace

template <typename T>
LaunchPoint<T> CalcLaunchPoint(const FlightCondition<T>& first) {
  using std::atan2;
  const Vec3<T>& v = first.v_earth_N;
  const bool vertical = !(Value(SafeHypot(v.x(), v.y())) >= kMinLaunchHorizontalSpeed);
  return {first.p_E, first.R_EN, first.geodetic.latitude_rad, first.geodetic.longitude_rad,
          vertical ? T(0.0) * v.x() : atan2(v.y(), v.x())};
}

template <typename T>
LaunchPoint<T> CalcLaunchPoint(const Model<T>& model, const TrajectorySample<T>& first) {
  const FlightCondition<T> fc =
      CalcFlightCondition(model, first.time_s, first.state, ConditionDetail::kFull);
  LaunchPoint<T> launch = CalcLaunchPoint(fc);
  if (model.launcher.present()) {
    // At rest on a launcher: the launcher's azimuth (north when it is vertical).
    using std::atan2;
    const Vec3<T> d_N = fc.R_EN.transpose() * model.launcher.direction_E;
    if (Value(SafeHypot(d_N.x(), d_N.y())) >= 1e-9) launch.azimuth_rad = atan2(d_N.y(), d_N.x());
  }
  return launch;
}

template <typename T>
LaunchRelativePosition<T> CalcLaunchRelative(const EarthModel& earth, const LaunchPoint<T>& launch,
                                             const Vec3<T>& p_E, const GeodeticPosition<T>& geodetic) {
  using std::cos;
  using std::sin;
  const Vec3<T> d_N = launch.R_EN.transpose() * (p_E - launch.p_E);  // NED at launch
  LaunchRelativePosition<T> out;
  out.north_m = d_N.x();
  out.east_m = d_N.y();
  out.up_m = -d_N.z();
  const T ca = cos(launch.azimuth_rad), sa = sin(launch.azimuth_rad);
  out.downrange_m = d_N.x() * ca + d_N.y() * sa;
  out.crossrange_m = d_N.y() * ca - d_N.x() * sa;
  out.ground_range_m =
      GreatCircleDistance(launch.latitude_rad, geodetic.latitude_rad,
                          geodetic.longitude_rad - launch.longitude_rad, earth.semi_major_axis_m);
  return out;
}

#define SIXDOF_INSTANTIATE_LAUNCH_FRAME(T)                                                      \
  template LaunchPoint<T> CalcLaunchPoint<T>(const FlightCondition<T>&);                        \
  template LaunchPoint<T> CalcLaunchPoint<T>(const Model<T>&, const TrajectorySample<T>&);      \
  template LaunchRelativePosition<T> CalcLaunchRelative<T>(                                     \
      const EarthModel&, const LaunchPoint<T>&, const Vec3<T>&, const GeodeticPosition<T>&);
SIXDOF_INSTANTIATE_LAUNCH_FRAME(double)
SIXDOF_INSTANTIATE_LAUNCH_FRAME(Jet)

}  // namespace sixdof
