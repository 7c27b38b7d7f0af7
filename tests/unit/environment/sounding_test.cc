// The sounding atmosphere (environment/sounding.h): hand-computed moist-air values at and
// between levels, a sounding sampled from US 1976 reproducing it, the blend into US 1976
// above the top, double vs Jet and Jet vs central differences, and held sounding winds.

#include "sixdof/environment/sounding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sixdof/core/scalar.h"
#include "sixdof/environment/us1976.h"
#include "sixdof/environment/wind.h"

namespace sixdof {
namespace {

constexpr double kRd = 8314.32 / 28.9644;  // J/(kg K), US 1976's R*/M0

double Relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// Two levels, 1000 m' apart, dry or with the vapour pressures e.
SoundingAtmosphere TwoLevels(std::vector<double> e = {}) {
  return SoundingAtmosphere({{0.0, 1000.0}, {100000.0, 88000.0}, {290.0, 283.5}, std::move(e)},
                            5000.0);
}

TEST(SoundingTest, SaturationVapourPressureIsBoltons) {
  EXPECT_DOUBLE_EQ(SaturationVapourPressurePa(273.15), 611.2);  // the formula's constant
  // 611.2 exp(17.67 * 20 / 263.5), by hand; the Smithsonian (Wexler) table: 2338.8 Pa.
  EXPECT_NEAR(SaturationVapourPressurePa(293.15), 2336.947123406443, 1e-9);
  EXPECT_LT(Relative(SaturationVapourPressurePa(293.15), 2338.8), 1e-3);
  EXPECT_NEAR(VapourPressureFromRelativeHumidityPa(50.0, 293.15), 1168.4735617032215, 1e-9);
  EXPECT_EQ(SaturationVapourPressurePa(173.0), 0.0);  // below -100 C: dry
}

TEST(SoundingTest, DryDensityFromTheGasLawAtAndBetweenLevels) {
  const SoundingAtmosphere s = TwoLevels();
  const AirProperties<double> ground = s.Calc(0.0);
  // p / (R_d T) = 100000 / (287.05307 * 290), by hand.
  EXPECT_NEAR(ground.density_kgpm3, 1.2012677089564794, 1e-15);
  EXPECT_DOUBLE_EQ(ground.pressure_pa, 100000.0);
  EXPECT_DOUBLE_EQ(ground.speed_of_sound_mps, std::sqrt(1.4 * kRd * 290.0));
  // Halfway (H = 500 m', z = 500.0393 m): T = 286.75 K; p = p0 exp(ln(p1/p0) w) with
  // w = ln(T/T0) / ln(T1/T0): 93842.30068 Pa; rho = p / (R_d T).
  const AirProperties<double> mid = s.Calc(500.03933126776);
  EXPECT_NEAR(mid.temperature_k, 286.75, 1e-10);
  EXPECT_LT(Relative(mid.pressure_pa, 93842.3006819816), 1e-12);
  EXPECT_LT(Relative(mid.density_kgpm3, 1.1400739462109934), 1e-12);
  EXPECT_LT(Relative(mid.speed_of_sound_mps, 339.4664280503951), 1e-12);
}

TEST(SoundingTest, HumidAirIsLighterAndFasterThanDry) {
  const SoundingAtmosphere s = TwoLevels({1700.0, 1200.0});
  // T_v = T / (1 - (e/p)(1 - eps)) = 291.8757 K at the ground; rho = p / (R_d T_v).
  EXPECT_LT(Relative(s.Calc(0.0).density_kgpm3, 1.1935479559818858), 1e-13);
  EXPECT_LT(Relative(VirtualTemperatureK(290.0, 100000.0, 1700.0), 291.87569200836214), 1e-14);
  // a = sqrt(1.4 R_d T (1 + 0.51 q)), q = eps e / (p - (1 - eps) e).
  EXPECT_LT(Relative(s.Calc(0.0).speed_of_sound_mps, 342.30991959715965), 1e-13);
  const AirProperties<double> mid = s.Calc(500.03933126776);
  EXPECT_LT(Relative(mid.pressure_pa, 93844.21835140436), 1e-12);  // the weight uses T_v
  EXPECT_LT(Relative(mid.density_kgpm3, 1.13348674329599), 1e-12);
  EXPECT_LT(Relative(mid.speed_of_sound_mps, 340.29606164510676), 1e-12);
  EXPECT_NEAR(mid.temperature_k, 286.75, 1e-10);  // the temperature itself, not T_v
  EXPECT_LT(mid.density_kgpm3, TwoLevels().Calc(500.03933126776).density_kgpm3);
}

TEST(SoundingTest, IsothermalLayerIsLogLinearInPressure) {
  const SoundingAtmosphere s({{0.0, 2000.0}, {50000.0, 40000.0}, {216.65, 216.65}, {}}, 5000.0);
  const double z = GeometricFromGeopotentialM(500.0);
  EXPECT_LT(Relative(s.Calc(z).pressure_pa, 50000.0 * std::pow(0.8, 0.25)), 1e-14);
}

/// US 1976 sampled every `step` m' of geopotential height from 0 to `top` (its layer
/// breakpoints 11, 20 and 32 km' are samples when step divides them).
SoundingLevels SampleUs1976(double step, double top) {
  SoundingLevels levels;
  for (double h = 0.0; h <= top + 1e-9; h += step) {
    const AirProperties<double> air = CalcUs1976(GeometricFromGeopotentialM(h));
    levels.geopotential_height_m.push_back(h);
    levels.pressure_pa.push_back(air.pressure_pa);
    levels.temperature_k.push_back(air.temperature_k);
  }
  return levels;
}

TEST(SoundingTest, SoundingSampledFromUs1976ReproducesIt) {
  const SoundingAtmosphere s(SampleUs1976(100.0, 30000.0), 5000.0);
  EXPECT_DOUBLE_EQ(s.MinAltitudeM(), 0.0);
  EXPECT_NEAR(s.TopAltitudeM(), 30142.25, 0.01);
  double worst[4] = {0.0, 0.0, 0.0, 0.0};
  for (double z = 0.0; z <= 50000.0; z += 7.3) {  // through the top and the blend
    const AirProperties<double> a = s.Calc(z);
    const AirProperties<double> b = CalcUs1976(z);
    worst[0] = std::max(worst[0], Relative(a.density_kgpm3, b.density_kgpm3));
    worst[1] = std::max(worst[1], Relative(a.pressure_pa, b.pressure_pa));
    worst[2] = std::max(worst[2], Relative(a.temperature_k, b.temperature_k));
    worst[3] = std::max(worst[3], Relative(a.speed_of_sound_mps, b.speed_of_sound_mps));
  }
  std::printf("US 1976 sampled every 100 m' to 30 km': worst relative rho %.2e, p %.2e, T %.2e, "
              "a %.2e (0 to 50 km)\n", worst[0], worst[1], worst[2], worst[3]);
  // What log-linear pressure between the same levels would give, midway in each layer:
  // h^2 g L / (8 R T^2), up to 5.9e-6, more than the 1e-6 asked.
  const SoundingLevels levels = SampleUs1976(100.0, 30000.0);
  double log_linear = 0.0;
  for (std::size_t i = 0; i + 1 < levels.pressure_pa.size(); ++i) {
    const double h = 0.5 * (levels.geopotential_height_m[i] + levels.geopotential_height_m[i + 1]);
    const double p = std::sqrt(levels.pressure_pa[i] * levels.pressure_pa[i + 1]);
    log_linear = std::max(log_linear, Relative(p, CalcUs1976(GeometricFromGeopotentialM(h)).pressure_pa));
  }
  std::printf("(log-linear pressure between the same levels: worst relative p %.2e)\n", log_linear);
  EXPECT_GT(log_linear, 2e-6);
  EXPECT_LT(worst[0], 1e-12);  // the issue asks 1e-6: only round-off remains
  EXPECT_LT(worst[1], 1e-12);
  EXPECT_LT(worst[2], 1e-13);
  EXPECT_LT(worst[3], 1e-13);
}

TEST(SoundingTest, BlendsIntoUs1976AboveTheTop) {
  SoundingLevels levels = SampleUs1976(500.0, 20000.0);
  for (double& p : levels.pressure_pa) p *= 1.05;       // a warmer, denser day
  for (double& t : levels.temperature_k) t += 6.0;
  const double depth = 4000.0;
  const SoundingAtmosphere s(levels, depth);
  const double top = s.TopAltitudeM();
  const AirProperties<double> below = s.Calc(top - 1e-7);
  const AirProperties<double> above = s.Calc(top + 1e-7);
  EXPECT_LT(Relative(above.density_kgpm3, below.density_kgpm3), 1e-10);  // continuous
  EXPECT_LT(Relative(above.pressure_pa, below.pressure_pa), 1e-10);
  EXPECT_LT(Relative(above.temperature_k, below.temperature_k), 1e-10);
  // Halfway up the blend (s = 1/2) the log-ratio to US 1976 is half the top's.
  const double z_half = GeometricFromGeopotentialM(20000.0 + 0.5 * depth);
  const double ratio_top = std::log(s.Calc(top).pressure_pa / CalcUs1976(top).pressure_pa);
  EXPECT_NEAR(std::log(s.Calc(z_half).pressure_pa / CalcUs1976(z_half).pressure_pa),
              0.5 * ratio_top, 1e-12);
  EXPECT_NEAR(ratio_top, std::log(1.05), 1e-12);
  // At and above the blend's top: US 1976 itself.
  for (double h : {24000.0, 24000.001, 30000.0, 80000.0}) {
    const double z = GeometricFromGeopotentialM(h);
    EXPECT_EQ(s.Calc(z).density_kgpm3, CalcUs1976(z).density_kgpm3) << h;
  }
  // The gas law holds through the blend: rho T / p is the same as at the top (dry air).
  const AirProperties<double> mid = s.Calc(z_half);
  EXPECT_NEAR(mid.density_kgpm3 * kRd * mid.temperature_k / mid.pressure_pa, 1.0, 1e-12);
}

TEST(SoundingTest, JetMatchesDoubleAndCentralDifferences) {
  SoundingLevels levels = SampleUs1976(250.0, 15000.0);
  for (std::size_t i = 0; i < levels.pressure_pa.size(); ++i) {
    levels.vapour_pressure_pa.push_back(levels.pressure_pa[i] * 0.01 * std::exp(-1e-3 * i));
    levels.temperature_k[i] += 3.0 * std::sin(0.3 * static_cast<double>(i));
  }
  const SoundingAtmosphere s(levels, 3000.0);
  double worst = 0.0;
  for (double z : {40.0, 1234.5, 7777.7, 14980.0, 15500.0, 17000.0}) {  // layers and blend
    Jet jz(z);
    jz.v[0] = 1.0;
    const AirProperties<Jet> j = s.Calc(jz);
    const AirProperties<double> d = s.Calc(z);
    // The values agree to round-off (Jet divides through a reciprocal).
    EXPECT_LT(Relative(j.density_kgpm3.a, d.density_kgpm3), 1e-15) << z;
    EXPECT_LT(Relative(j.pressure_pa.a, d.pressure_pa), 1e-15) << z;
    EXPECT_LT(Relative(j.temperature_k.a, d.temperature_k), 1e-15) << z;
    EXPECT_LT(Relative(j.speed_of_sound_mps.a, d.speed_of_sound_mps), 1e-15) << z;
    const double step = 0.5;  // m, inside one layer at every z above
    const auto fd = [&](auto member) {
      return ((s.Calc(z + step).*member) - (s.Calc(z - step).*member)) / (2.0 * step);
    };
    // {Jet derivative, central difference, value}
    const double rows[4][3] = {
        {j.density_kgpm3.v[0], fd(&AirProperties<double>::density_kgpm3), d.density_kgpm3},
        {j.pressure_pa.v[0], fd(&AirProperties<double>::pressure_pa), d.pressure_pa},
        {j.temperature_k.v[0], fd(&AirProperties<double>::temperature_k), d.temperature_k},
        {j.speed_of_sound_mps.v[0], fd(&AirProperties<double>::speed_of_sound_mps),
         d.speed_of_sound_mps}};
    for (const auto& [ad, cd, value] : rows) {
      // Truncation (h^2/6 times the third derivative) ~1e-9 relative; round-off ~1e-16 value/h.
      const double tolerance = 1e-7 * std::abs(cd) + 1e-13 * value;
      worst = std::max(worst, std::abs(ad - cd) / std::abs(cd));
      EXPECT_NEAR(ad, cd, tolerance) << z;
    }
  }
  std::printf("sounding: Jet vs central differences (0.5 m), worst relative %.1e\n", worst);
}

TEST(SoundingTest, SoundingWindsHoldTheirEndValues) {
  WindModel w;
  w.first = LinearTable1D({100.0, 1100.0}, {2.0, 12.0});
  w.second = LinearTable1D({100.0, 1100.0}, {-1.0, 3.0});
  w.hold_outside = true;
  EXPECT_DOUBLE_EQ(w.CalcVelocityNed(600.0).x(), 7.0);
  EXPECT_DOUBLE_EQ(w.CalcVelocityNed(5000.0).x(), 12.0);
  EXPECT_DOUBLE_EQ(w.CalcVelocityNed(5000.0).y(), 3.0);
  EXPECT_DOUBLE_EQ(w.CalcVelocityNed(0.0).x(), 2.0);
  Jet h(5000.0);
  h.v[0] = 1.0;
  EXPECT_EQ(w.CalcVelocityNed(h).x().v[0], 0.0);
  w.hold_outside = false;  // the report's FROMRA extrapolates
  EXPECT_DOUBLE_EQ(w.CalcVelocityNed(2100.0).x(), 22.0);
}

}  // namespace
}  // namespace sixdof
