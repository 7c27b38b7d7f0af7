#include "sixdof/environment/earth.h"

#include <gtest/gtest.h>

#include <initializer_list>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"

namespace sixdof {
namespace {

constexpr double kFt = units::kFootToMeter;

TEST(EarthTest, J2GravityAt30000FtOverTheEquatorMatchesNesc) {
  // NESC README: 32.10653595 ft/s^2 at 30000 ft over the equator (sim_05), printed to 10
  // significant digits: agree to 1e-8 ft/s^2.
  const EarthModel earth = EarthModel::Wgs84(7.292115e-5);
  const Vec3<double> p(earth.semi_major_axis_m + 30000 * kFt, 0, 0);
  EXPECT_NEAR(earth.CalcGravity(p).norm() / kFt, 32.10653595, 1e-8);
  const Vec3<double> sea(earth.semi_major_axis_m, 0, 0);
  EXPECT_NEAR(earth.CalcGravity(sea).norm() / kFt, 32.19881021, 1e-8);
}

TEST(EarthTest, InverseSquareGravityOnTheNescSphere) {
  // NESC README: 32.12631207 ft/s^2 at 30000 ft above the sphere of cases 4-5.
  const EarthModel earth = EarthModel::Sphere(6371007.1809, 3.986004418e14, 0.0);
  const Vec3<double> p(0, earth.semi_major_axis_m + 30000 * kFt, 0);
  EXPECT_NEAR(earth.CalcGravity(p).norm() / kFt, 32.12631207, 1e-8);
}

TEST(EarthTest, J2PullsTowardTheEquatorialPlaneOffTheEquator) {
  const EarthModel earth = EarthModel::Wgs84(0.0);
  const Vec3<double> p(4.5e6, 0, 4.5e6);
  const Vec3<double> g = earth.CalcGravity(p);
  EarthModel spherical = earth;
  spherical.gravity = GravityModel::kInverseSquare;
  const Vec3<double> g0 = spherical.CalcGravity(p);
  // J2 adds a component toward the equator: |g_z| grows relative to the point mass.
  EXPECT_GT(std::abs(g.z()) / std::abs(g.x()), std::abs(g0.z()) / std::abs(g0.x()));
}

TEST(EarthTest, GeodeticRoundTrip) {
  const EarthModel earth = EarthModel::Wgs84(7.292115e-5);
  for (double lat : {-89.9, -60.0, -1.0, 0.0, 30.0, 45.0, 89.99}) {
    for (double lon : {-179.0, 0.0, 90.0}) {
      for (double alt : {-4000.0, 0.0, 9144.0, 1e5, 9e5}) {
        GeodeticPosition<double> g{lat * units::kDegToRad, lon * units::kDegToRad, alt};
        const Vec3<double> p = earth.CalcEarthFixed(g);
        const GeodeticPosition<double> back = earth.CalcGeodetic(p);
        // Bowring's iteration (2 passes) is at round-off: the position's own round-off
        // (1e-9 m in 6.4e6 m) is 2e-16 rad, the height's a few ulp of a (~1e-9 m).
        EXPECT_NEAR(back.latitude_rad, g.latitude_rad, 1e-14) << lat << " " << alt;
        EXPECT_NEAR(back.longitude_rad, g.longitude_rad, 1e-14);
        EXPECT_NEAR(back.altitude_m, alt, 1e-8);
      }
    }
  }
}

TEST(EarthTest, OnePassHeightIsAtRoundOff) {
  // VerticalDetail::kHeight (one Bowring pass, the right-hand side's) against the exact height
  // and the full conversion: a pass's latitude error (up to 4e-9 rad at 3000 km) enters the
  // height only squared, so one pass is already at the height's round-off (~1e-9 m); and the
  // axes of kAxes are those of the latitude and longitude of kAll.
  using Detail = EarthModel::VerticalDetail;
  const EarthModel earth = EarthModel::Wgs84(0.0);
  for (double lat = -90.0; lat <= 90.0; lat += 0.5) {
    for (double alt : {-4000.0, 0.0, 1.0e4, 1.0e5, 1.0e6, 3.0e6}) {
      const GeodeticPosition<double> g{lat * units::kDegToRad, 2.0, alt};
      const Vec3<double> p = earth.CalcEarthFixed(g);
      const auto height = earth.CalcLocalVertical(p, Detail::kHeight);
      const auto axes = earth.CalcLocalVertical(p, Detail::kAxes);
      const auto all = earth.CalcLocalVertical(p, Detail::kAll);
      EXPECT_NEAR(height.position.altitude_m, alt, 1e-8) << lat << " " << alt;
      EXPECT_NEAR(height.position.altitude_m, all.position.altitude_m, 1e-8) << lat << " " << alt;
      EXPECT_EQ(height.position.latitude_rad, 0.0);
      EXPECT_EQ(axes.position.altitude_m, all.position.altitude_m);
      const Mat3<double> r = EarthModel::CalcR_EN(all.position.latitude_rad, all.position.longitude_rad);
      EXPECT_LT((axes.R_EN - r).cwiseAbs().maxCoeff(), 1e-15) << lat << " " << alt;
      EXPECT_EQ((axes.R_EN - all.R_EN).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(EarthTest, HeightJetIsTheUnitNormal) {
  // d h / d p_E is the outward unit normal, minus R_EN's down column, for the one-pass and the
  // full conversion (AD against the closed form, 1e-12: a few ulp of the cosines); the value
  // part is the double result bit for bit, and central differences (1 m steps: truncation
  // ~ h^2 / R^2 ~ 1e-14, round-off ~ 1e-9 m / 1 m) agree to 1e-8.
  using Detail = EarthModel::VerticalDetail;
  const EarthModel earth = EarthModel::Wgs84(7.292115e-5);
  for (const Vec3<double>& pd : {Vec3<double>(4.0e6, 3.0e6, 3.5e6), Vec3<double>(0.0, 0.0, 6.4e6),
                                 Vec3<double>(-6.4e6, 1.0e3, -2.0e2)}) {
    const Vec3<Jet> p(Jet(pd.x(), 0), Jet(pd.y(), 1), Jet(pd.z(), 2));
    for (const Detail detail : {Detail::kHeight, Detail::kAll}) {
      const Jet h = earth.CalcLocalVertical(p, detail).position.altitude_m;
      EXPECT_EQ(h.a, earth.CalcLocalVertical(pd, detail).position.altitude_m);
      const Vec3<double> up = -earth.CalcLocalVertical(pd).R_EN.col(2);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(h.v[k], up(k), 1e-12) << pd.transpose() << " " << k;
        Vec3<double> dp = Vec3<double>::Zero();
        dp(k) = 1.0;
        const double fd = (earth.CalcLocalVertical<double>(pd + dp, detail).position.altitude_m -
                           earth.CalcLocalVertical<double>(pd - dp, detail).position.altitude_m) / 2.0;
        EXPECT_NEAR(h.v[k], fd, 1e-8);
      }
    }
  }
}

TEST(EarthTest, NedAxesAtTheOrigin) {
  const Mat3<double> r = EarthModel::CalcR_EN(0.0, 0.0);
  EXPECT_NEAR((r.col(0) - Vec3<double>(0, 0, 1)).norm(), 0, 1e-15);   // north = +z
  EXPECT_NEAR((r.col(1) - Vec3<double>(0, 1, 0)).norm(), 0, 1e-15);   // east = +y
  EXPECT_NEAR((r.col(2) - Vec3<double>(-1, 0, 0)).norm(), 0, 1e-15);  // down = -x
}

TEST(EarthTest, GravityJetMatchesFiniteDifference) {
  const EarthModel earth = EarthModel::Wgs84(7.292115e-5);
  const Vec3<Jet> p(Jet(4.0e6, 0), Jet(3.0e6, 1), Jet(3.5e6, 2));
  const Vec3<Jet> g = earth.CalcGravity(p);
  const Vec3<double> pd(4.0e6, 3.0e6, 3.5e6);
  for (int k = 0; k < 3; ++k) {
    Vec3<double> dp = Vec3<double>::Zero();
    dp(k) = 1.0;  // 1 m step: truncation error ~ g''' h^2 ~ 1e-18
    const Vec3<double> fd = (earth.CalcGravity<double>(pd + dp) - earth.CalcGravity<double>(pd - dp)) / 2.0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(g(i).a, earth.CalcGravity(pd)(i));
      EXPECT_NEAR(g(i).v[k], fd(i), 1e-6 * std::abs(fd(i)) + 1e-15);
    }
  }
}

}  // namespace
}  // namespace sixdof
