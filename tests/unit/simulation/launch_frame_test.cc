// The launch-relative columns of trajectory.csv (north_m, east_m, up_m, downrange_m,
// crossrange_m, ground_range_m; simulation/launch_frame.h): on hand-built points 1 km from the
// launch point, and along the NESC eastward and northward cannonballs (cases 9 and 10) against
// the WGS-84 geodesic (Vincenty's inverse formula, written here) and the haversine on the
// sphere of radius a.

#include "sixdof/simulation/launch_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sixdof/core/units.h"
#include "sixdof/dynamics/initial_state.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/study/run_problem.h"
#include "support/reference.h"

namespace sixdof {
namespace {

constexpr double kDeg = units::kDegToRad;

/// A coasting sphere (only the position and velocity matter here).
Model<double> PointModel(const EarthModel& earth) {
  Model<double> m;
  m.earth = earth;
  m.mass = {10.0, Vec3<double>(1.0, 1.0, 1.0)};
  m.aero.constant.reference_area_m2 = 0.01;
  m.aero.constant.drag_coefficient = 0.3;
  return m;
}

/// A sample at rest relative to the Earth at (latitude, longitude, height) at time t, or moving
/// with the Earth-relative NED velocity v_N.
TrajectorySample<double> SampleAt(const Model<double>& m, double latitude_rad, double longitude_rad,
                                  double height_m, double time_s,
                                  const Vec3<double>& v_N = Vec3<double>::Zero()) {
  const GeodeticInitialConditions<double> ic{{latitude_rad, longitude_rad, height_m}, v_N, 0.0,
                                             0.0, 0.0, Vec3<double>::Zero(), true};
  return {time_s, CalcGeodeticInitialState(m, ic, time_s), 0.0};
}

/// Meridian radius of curvature M at a geodetic latitude.
double MeridianRadius(const EarthModel& e, double latitude_rad) {
  const double w2 = 1.0 - e.EccentricitySquared() * std::sin(latitude_rad) * std::sin(latitude_rad);
  return e.semi_major_axis_m * (1.0 - e.EccentricitySquared()) / (w2 * std::sqrt(w2));
}

/// A point 1000 m north of the launch point along the meridian, both on the surface (height
/// 0): the launch moving at azimuth 30 deg, the point sampled 100 s later (the Earth has
/// turned 0.4 deg: the columns are Earth-fixed). The tangent plane's north is the chord's
/// projection, R sin(theta) = d - d^3 / (6 R^2) (4e-6 m below d at 1 km), and up = -R (1 - cos
/// theta) = -d^2 / (2 R) + O(d^4 / R^3) (1.6e-10 m); R is the meridian's radius of curvature.
void CheckThousandMetresNorth(const EarthModel& earth, double latitude_rad, double arc_tolerance_m) {
  const Model<double> m = PointModel(earth);
  const double d = 1000.0;
  // Latitude step over the meridian radius at the midpoint: the arc is d to O(d^3 M'' / M^3).
  double dlat = d / MeridianRadius(earth, latitude_rad);
  dlat = d / MeridianRadius(earth, latitude_rad + 0.5 * dlat);
  const double radius = MeridianRadius(earth, latitude_rad + 0.5 * dlat);
  const double az = 30.0 * kDeg;
  const LaunchPoint<double> launch = CalcLaunchPoint(
      m, SampleAt(m, latitude_rad, 0.4, 0.0, 0.0, Vec3<double>(std::cos(az), std::sin(az), 0.0)));
  EXPECT_NEAR(launch.azimuth_rad, az, 1e-12);
  const OutputRow<double> row =
      CalcOutputRow(m, SampleAt(m, latitude_rad + dlat, 0.4, 0.0, 100.0), launch);
  const double north = d - d * d * d / (6.0 * radius * radius);
  EXPECT_NEAR(row[kColLaunchNorth], north, arc_tolerance_m);
  EXPECT_NEAR(row[kColLaunchEast], 0.0, 1e-8);  // round-off of 6.4e6 m coordinates
  EXPECT_NEAR(row[kColLaunchUp], -d * d / (2.0 * radius), 1e-7);
  EXPECT_NEAR(row[kColDownrange], row[kColLaunchNorth] * std::cos(az), 1e-9);
  EXPECT_NEAR(row[kColCrossrange], -row[kColLaunchNorth] * std::sin(az), 1e-9);  // to the left
  // Haversine on the sphere of radius a: d a / M.
  EXPECT_NEAR(row[kColGroundRange], earth.semi_major_axis_m * dlat, 1e-6);
}

TEST(LaunchFrameTest, APointOneKilometreNorthOnTheSphere) {
  // On the sphere the meridian radius is R and the arc is exact: only round-off remains.
  CheckThousandMetresNorth(EarthModel::Sphere(6371000.0, 3.986e14, 7.292115e-5), 0.6, 1e-8);
}

TEST(LaunchFrameTest, APointOneKilometreNorthOnWgs84) {
  // The midpoint meridian radius gives the arc to ~d^3 |M''| / (24 M^3) ~ 1e-12 m; the
  // remaining difference is round-off and the ellipsoid's normal section against the
  // meridian, which coincide: 1e-7 m.
  CheckThousandMetresNorth(EarthModel::Wgs84(7.292115e-5), 0.6, 1e-7);
}

TEST(LaunchFrameTest, TheFirstSampleIsTheOriginAndAVerticalLaunchPointsNorth) {
  const Model<double> m = PointModel(EarthModel::Wgs84(7.292115e-5));
  const TrajectorySample<double> first = SampleAt(m, 0.2, -2.0, 10.0, 0.0, Vec3<double>(0, 0, -50));
  const LaunchPoint<double> launch = CalcLaunchPoint(m, first);
  EXPECT_EQ(launch.azimuth_rad, 0.0);
  const OutputRow<double> row = CalcOutputRow(m, first, launch);
  for (int c = kColLaunchNorth; c <= kColGroundRange; ++c) EXPECT_EQ(row[c], 0.0) << c;
  // Without a launch point the columns are NaN, not zeros that look like data.
  const OutputRow<double> bare = CalcOutputRow(m, first);
  for (int c = kColLaunchNorth; c <= kColGroundRange; ++c) EXPECT_TRUE(std::isnan(bare[c])) << c;
  EXPECT_EQ(bare[kColAltitude], row[kColAltitude]);
}

// ---------------------------------------------------------------------------------------
// NESC cases 9 and 10 against the geodesic.

/// Distance (m) and forward azimuth (rad) of the WGS-84 geodesic between two surface points:
/// Vincenty's inverse formula (1975), iterated on the auxiliary sphere to 1e-13 rad; ~0.1 mm.
struct Geodesic {
  double distance_m = 0.0;
  double azimuth_rad = 0.0;
};
Geodesic VincentyInverse(const EarthModel& e, double lat1, double lon1, double lat2, double lon2) {
  const double a = e.semi_major_axis_m, f = e.flattening, b = a * (1.0 - f);
  const double u1 = std::atan((1.0 - f) * std::tan(lat1)), u2 = std::atan((1.0 - f) * std::tan(lat2));
  const double su1 = std::sin(u1), cu1 = std::cos(u1), su2 = std::sin(u2), cu2 = std::cos(u2);
  const double l = lon2 - lon1;
  double lambda = l, sin_sigma = 0, cos_sigma = 0, sigma = 0, cos2_alpha = 0, cos_2sm = 0;
  for (int i = 0; i < 200; ++i) {
    const double sl = std::sin(lambda), cl = std::cos(lambda);
    sin_sigma = std::hypot(cu2 * sl, cu1 * su2 - su1 * cu2 * cl);
    if (sin_sigma == 0.0) return {};  // coincident points
    cos_sigma = su1 * su2 + cu1 * cu2 * cl;
    sigma = std::atan2(sin_sigma, cos_sigma);
    const double sin_alpha = cu1 * cu2 * sl / sin_sigma;
    cos2_alpha = 1.0 - sin_alpha * sin_alpha;
    cos_2sm = cos2_alpha != 0.0 ? cos_sigma - 2.0 * su1 * su2 / cos2_alpha : 0.0;  // equatorial line
    const double c = f / 16.0 * cos2_alpha * (4.0 + f * (4.0 - 3.0 * cos2_alpha));
    const double next = l + (1.0 - c) * f * sin_alpha *
                                (sigma + c * sin_sigma * (cos_2sm + c * cos_sigma * (-1.0 + 2.0 * cos_2sm * cos_2sm)));
    const bool done = std::abs(next - lambda) < 1e-13;
    lambda = next;
    if (done) break;
  }
  const double u_sq = cos2_alpha * (a * a - b * b) / (b * b);
  const double big_a = 1.0 + u_sq / 16384.0 * (4096.0 + u_sq * (-768.0 + u_sq * (320.0 - 175.0 * u_sq)));
  const double big_b = u_sq / 1024.0 * (256.0 + u_sq * (-128.0 + u_sq * (74.0 - 47.0 * u_sq)));
  const double d_sigma =
      big_b * sin_sigma *
      (cos_2sm + big_b / 4.0 * (cos_sigma * (-1.0 + 2.0 * cos_2sm * cos_2sm) -
                                big_b / 6.0 * cos_2sm * (-3.0 + 4.0 * sin_sigma * sin_sigma) *
                                    (-3.0 + 4.0 * cos_2sm * cos_2sm)));
  const double sl = std::sin(lambda), cl = std::cos(lambda);
  return {b * big_a * (sigma - d_sigma), std::atan2(cu2 * sl, cu1 * su2 - su1 * cu2 * cl)};
}

/// The haversine, written out again (the test's own): distance on the sphere of radius r.
double Haversine(double r, double lat1, double lon1, double lat2, double lon2) {
  const double h = std::pow(std::sin(0.5 * (lat2 - lat1)), 2) +
                   std::cos(lat1) * std::cos(lat2) * std::pow(std::sin(0.5 * (lon2 - lon1)), 2);
  return 2.0 * r * std::asin(std::sqrt(h));
}

/// Every sample of an NESC cannonball: the tangent-plane position against the geodesic s from
/// the launch point to the sample's foot point, with azimuth alpha, at height h. To first
/// order the plane's horizontal position is s (1 + h / rho) along alpha (the foot point's
/// chord plus the height along a normal tilted by theta = s / rho), and up = h - s^2 / (2 rho),
/// with rho the radius of curvature at launch along alpha (Euler: 1 / rho = cos^2 alpha / M +
/// sin^2 alpha / N). The neglected terms are the chord's s^3 / (6 rho^2) in the horizontal
/// (1.3 mm at the 6.9 km of these flights) and the height's h theta^2 / 2 in up (1.8 mm at
/// 3.1 km); M and N change by 1e-8 relative over 7 km from the equator. Each sample is held
/// to twice their sum (6 mm at the end): the O(s^3 / R^2) of the tangent plane against the
/// geodesic, no more. The ground range is the haversine on the sphere of radius a, to
/// round-off.
void CheckAgainstGeodesic(const std::string& file, double expected_azimuth_deg) {
  ProblemSpec spec = LoadProblem(testing::SourceDir() / file);
  ValidateProblem(spec);
  const RunResult run = RunProblem(spec);
  ASSERT_TRUE(run.result.ok()) << run.result.message;
  const EarthModel& e = run.scenario.model.earth;
  const std::vector<OutputRow<double>> rows = CalcOutputRows(run.scenario.model, run.result);
  const OutputRow<double>& first = rows.front();
  ASSERT_NEAR(first[kColAzimuth], expected_azimuth_deg, 1e-9);
  const double lat0 = first[kColLatitude] * kDeg, lon0 = first[kColLongitude] * kDeg;
  const double w2 = 1.0 - e.EccentricitySquared() * std::sin(lat0) * std::sin(lat0);
  const double m_radius = e.semi_major_axis_m * (1.0 - e.EccentricitySquared()) / (w2 * std::sqrt(w2));
  const double n_radius = e.semi_major_axis_m / std::sqrt(w2);
  const double a0 = first[kColAzimuth] * kDeg;
  double farthest = 0.0;
  for (const OutputRow<double>& row : rows) {
    const double lat = row[kColLatitude] * kDeg, lon = row[kColLongitude] * kDeg, h = row[kColAltitude];
    const Geodesic g = VincentyInverse(e, lat0, lon0, lat, lon);
    const double ca = std::cos(g.azimuth_rad), sa = std::sin(g.azimuth_rad);
    const double rho = 1.0 / (ca * ca / m_radius + sa * sa / n_radius);
    const double horizontal = g.distance_m * (1.0 + h / rho);
    const double north = horizontal * ca, east = horizontal * sa;
    const double t = row[kColTime], s = g.distance_m, theta = s / rho;
    const double tol = 2.0 * (s * theta * theta / 6.0 + h * theta * theta / 2.0) + 1e-6;
    EXPECT_NEAR(row[kColLaunchNorth], north, tol) << file << " t = " << t;
    EXPECT_NEAR(row[kColLaunchEast], east, tol) << file << " t = " << t;
    EXPECT_NEAR(row[kColLaunchUp], h - s * s / (2.0 * rho), tol) << file << " t = " << t;
    EXPECT_NEAR(row[kColDownrange], north * std::cos(a0) + east * std::sin(a0), tol) << t;
    EXPECT_NEAR(row[kColCrossrange], east * std::cos(a0) - north * std::sin(a0), tol) << t;
    EXPECT_NEAR(row[kColGroundRange], Haversine(e.semi_major_axis_m, lat0, lon0, lat, lon), 1e-6) << t;
    farthest = std::max(farthest, g.distance_m);
  }
  EXPECT_GT(farthest, 6500.0);  // the scale of the tolerances above
}

TEST(LaunchFrameTest, NescCase9EastwardCannonballFollowsTheGeodesic) {
  CheckAgainstGeodesic("problems/nesc/atmos_09.toml", 90.0);
}

TEST(LaunchFrameTest, NescCase10NorthwardCannonballFollowsTheGeodesic) {
  CheckAgainstGeodesic("problems/nesc/atmos_10.toml", 0.0);
}

}  // namespace
}  // namespace sixdof
