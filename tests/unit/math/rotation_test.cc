#include "sixdof/math/rotation.h"

#include <gtest/gtest.h>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"

namespace sixdof {
namespace {

// Round trips are exact up to a few ulps of the trigonometric functions: 1e-14 rad.
constexpr double kRoundTripTolerance = 1e-14;

TEST(RotationTest, EulerRoundTripOverAllOctants) {
  for (double yaw : {-179.0, -91.0, -10.0, 0.0, 45.0, 135.0, 179.5}) {
    for (double pitch : {-89.0, -45.0, 0.0, 30.0, 89.0}) {
      for (double roll : {-170.0, -30.0, 0.0, 60.0, 175.0}) {
        const Mat3<double> r = DcmFromEuler321(yaw * units::kDegToRad, pitch * units::kDegToRad,
                                               roll * units::kDegToRad);
        const Vec3<double> e = Euler321FromDcm(r);
        EXPECT_NEAR(e(0), yaw * units::kDegToRad, kRoundTripTolerance * 10);
        EXPECT_NEAR(e(1), pitch * units::kDegToRad, kRoundTripTolerance * 1e3);  // asin near +-90
        EXPECT_NEAR(e(2), roll * units::kDegToRad, kRoundTripTolerance * 10);
      }
    }
  }
}

TEST(RotationTest, DcmFromEulerIsOrthonormal) {
  const Mat3<double> r = DcmFromEuler321(0.3, -0.7, 2.1);
  EXPECT_NEAR((r * r.transpose() - Mat3<double>::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-15);
}

TEST(RotationTest, YawNinetyPointsBodyXEast) {
  // NED: body x after a 90 deg yaw is east (0, 1, 0).
  const Mat3<double> r = DcmFromEuler321(units::kPi / 2, 0.0, 0.0);
  EXPECT_NEAR((r.col(0) - Vec3<double>(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.col(1) - Vec3<double>(-1, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(RotationTest, PassiveElementaryRotationsMatchTheReport) {
  // Eq 28: RotZ(a) = [[c, s, 0], [-s, c, 0], [0, 0, 1]].
  const Mat3<double> z = RotZ(0.4);
  EXPECT_DOUBLE_EQ(z(0, 1), std::sin(0.4));
  EXPECT_DOUBLE_EQ(z(1, 0), -std::sin(0.4));
  const Mat3<double> y = RotY(0.4);
  EXPECT_DOUBLE_EQ(y(0, 2), -std::sin(0.4));
  const Mat3<double> x = RotX(0.4);
  EXPECT_DOUBLE_EQ(x(1, 2), std::sin(0.4));
}

TEST(RotationTest, OrthogonalizationRemovesSmallErrors) {
  Mat3<double> r = DcmFromEuler321(0.2, 0.1, -0.4);
  r(0, 1) += 1e-6;
  r(2, 2) -= 2e-6;
  const Mat3<double> corrected = OrthogonalizeDcm(r, 3);
  // The iteration converges quadratically: 1e-6 -> 1e-12 -> round-off.
  EXPECT_LT((corrected * corrected.transpose() - Mat3<double>::Identity()).norm(), 1e-14);
  EXPECT_LT((corrected - r).norm(), 3e-6);
}

TEST(RotationTest, JetAgreesWithDouble) {
  Jet yaw(0.3, 0), pitch(-0.2, 1), roll(1.1, 2);
  const Mat3<Jet> rj = DcmFromEuler321(yaw, pitch, roll);
  const Mat3<double> rd = DcmFromEuler321(0.3, -0.2, 1.1);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(rj(i, j).a, rd(i, j));
  // Derivative with respect to yaw against a central difference (h = 1e-6: error ~1e-12).
  const double h = 1e-6;
  const Mat3<double> dr = (DcmFromEuler321(0.3 + h, -0.2, 1.1) - DcmFromEuler321(0.3 - h, -0.2, 1.1)) / (2 * h);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(rj(i, j).v[0], dr(i, j), 1e-9);
  const Vec3<Jet> e = Euler321FromDcm(rj);
  EXPECT_NEAR(e(0).v[0], 1.0, 1e-12);
  EXPECT_NEAR(e(1).v[1], 1.0, 1e-12);
  EXPECT_NEAR(e(2).v[2], 1.0, 1e-12);
}

TEST(RotationTest, TimesSkewIsTheProductWithTheSkewMatrix) {
  // r [w x] from its 18 nonzero products: the values of r * Skew(w) (the same sums; the zero
  // terms only add +-0), for double and for the value and derivative parts of a Jet.
  const Mat3<double> r = DcmFromEuler321(0.3, -0.7, 1.9);
  const Vec3<double> w(3.0, -0.25, 0.125e-3);
  EXPECT_EQ((TimesSkew(r, w) - r * Skew(w)).cwiseAbs().maxCoeff(), 0.0);
  const Mat3<Jet> rj = DcmFromEuler321(Jet(0.3, 0), Jet(-0.7, 1), Jet(1.9, 2));
  const Vec3<Jet> wj(Jet(3.0, 3), Jet(-0.25), Jet(0.125e-3));
  const Mat3<Jet> a = TimesSkew(rj, wj), b = rj * Skew(wj);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(a(i, j).a, b(i, j).a);
      EXPECT_LT((a(i, j).v - b(i, j).v).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

}  // namespace
}  // namespace sixdof
