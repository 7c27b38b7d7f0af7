// The constant-coefficient model's body-fixed pitching moment C_m0 (a configurational
// asymmetry, issue #13's sounding rocket): its direction in the rolling and non-rolling
// frames, its derivative, and the linear theory's trim angle |C_m0 / C_m_alpha|.

#include <gtest/gtest.h>

#include <cmath>

#include "sixdof/analysis/linear_aero.h"
#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/vehicle/aero_model.h"

namespace sixdof {
namespace {

template <typename T>
AeroModel<T> Model(const T& cm0) {
  AeroModel<T> m;
  m.kind = AeroKind::kConstant;
  m.constant.reference_area_m2 = T(0.02);
  m.constant.reference_length_m = Vec3<T>(T(0.16), T(0.16), T(0.16));
  m.constant.pitching_moment_slope_per_rad = T(-12.0);
  m.constant.pitching_moment_coefficient = cm0;
  return m;
}

template <typename T>
AeroInput<T> AxialFlow(double roll_nonrolling_rad) {
  AeroInput<T> in{};
  in.v_air_B = Vec3<T>(T(300.0), T(0.0), T(0.0));
  in.airspeed_mps = T(300.0);
  in.dynamic_pressure_pa = T(0.5 * 1.2 * 300.0 * 300.0);
  in.roll_nonrolling_rad = T(roll_nonrolling_rad);
  in.w_B = in.w_air_B = Vec3<T>::Zero();
  return in;
}

TEST(ConstantAero, BodyFixedPitchingMomentInBothFrames) {
  const double qsl = 0.5 * 1.2 * 300.0 * 300.0 * 0.02 * 0.16;
  const double cm0 = 0.003;
  // Rolling frame (phi' = 0): along the body's y axis. The products differ from the
  // formula's only in order: 4 ulp.
  const AeroLoads<double> rolling = CalcAeroLoads(Model(cm0), AxialFlow<double>(0.0));
  EXPECT_NEAR(rolling.moment_B.y(), qsl * cm0, 4e-16 * qsl * cm0);
  EXPECT_EQ(rolling.moment_B.z(), 0.0);
  // Non-rolling frame with the body rolled 90 deg: the moment has turned to z.
  const AeroLoads<double> turned = CalcAeroLoads(Model(cm0), AxialFlow<double>(units::kPi / 2));
  EXPECT_NEAR(turned.moment_B.y(), 0.0, 1e-15 * qsl * cm0);
  EXPECT_NEAR(turned.moment_B.z(), qsl * cm0, 4e-16 * qsl * cm0);
  // No C_m0: nothing at zero incidence.
  EXPECT_EQ(CalcAeroLoads(Model(0.0), AxialFlow<double>(0.0)).moment_B.norm(), 0.0);
}

TEST(ConstantAero, PitchingMomentCoefficientDerivativeAndTrim) {
  const double cm0 = 0.003, phi = 0.7;
  // Linear in C_m0: the Jet derivative is the moment per unit C_m0 exactly (to rounding).
  const AeroLoads<Jet> jet = CalcAeroLoads(Model(Jet(cm0, 0)), AxialFlow<Jet>(phi));
  const AeroLoads<double> unit = CalcAeroLoads(Model(1.0), AxialFlow<double>(phi));
  EXPECT_NEAR(jet.moment_B.y().v[0], unit.moment_B.y(), 1e-15 * std::abs(unit.moment_B.y()));
  EXPECT_NEAR(jet.moment_B.z().v[0], unit.moment_B.z(), 1e-15 * std::abs(unit.moment_B.z()));
  EXPECT_EQ(jet.moment_B.y().a, CalcAeroLoads(Model(cm0), AxialFlow<double>(phi)).moment_B.y());
  // The linear theory's asymmetry: |C_m0|, trimming at |C_m0 / C_m_alpha| rad.
  const LinearAeroCoefficients<double> linear = CalcLinearAeroCoefficients(Model(-cm0), 0.8);
  EXPECT_EQ(linear.asymmetry_moment, cm0);
  EXPECT_NEAR(linear.trim_angle_rad, cm0 / 12.0, 1e-18);
}

}  // namespace
}  // namespace sixdof
