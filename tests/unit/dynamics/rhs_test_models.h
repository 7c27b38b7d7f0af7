#pragma once
// Models for the right-hand-side tests (rhs_allocation_test.cc, rhs_fast_path_test.cc): the
// report's table model with 2-D and 3-D tables (one monotone cubic), C_mq tabulated in
// alpha_bar, a wind and a density deviation, on WGS-84 with J2 and US 1976.

#include <cmath>
#include <memory>
#include <vector>

#include "sixdof/core/units.h"
#include "sixdof/dynamics/initial_state.h"
#include "sixdof/simulation/scenario.h"

namespace sixdof::testing {

template <typename T>
Scenario<T> TableModelWithWind() {
  Scenario<T> s;
  s.model.earth = EarthModel::Wgs84(7.292115e-5);
  s.model.wind = WindModel::FromSpeedAndAzimuth(8.0, 0.7);
  s.model.atmosphere.density_deviation = LinearTable1D({0.0, 20000.0}, {0.02, -0.03});
  s.model.mass = {T(1.6), Vec3<T>(T(1.8e-4), T(1.2e-2), T(1.2e-2))};
  NolAero<T>& nol = s.model.aero.nol;
  s.model.aero.kind = AeroKind::kNol;
  nol.reference_area_m2 = T(7.0686e-4);
  nol.reference_length_m = T(0.03);
  nol.fin_cant_rad = T(0.01);
  nol.asymmetry_a_rad = T(0.002);
  nol.roll_symmetry = RollSymmetry::k90;
  const std::vector<double> mach = {0.5, 1.1, 2.0, 3.0, 4.5}, aoa = {0, 4, 10, 20};
  const std::vector<double> roll = {0, 30, 60, 90};
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    std::vector<std::vector<double>> grid = {mach, aoa};
    if (NolCoefficientIsRollDependent(c)) grid.push_back(roll);
    std::size_t n = 1;
    for (const auto& g : grid) n *= g.size();
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = 0.01 * std::sin(0.37 * static_cast<double>(i + c));
    const Interpolation mode = c == kNolCm ? Interpolation::kMonotoneCubic : Interpolation::kLinear;
    nol.coefficients[static_cast<std::size_t>(c)].table =
        std::make_shared<const Table>(NolCoefficientName(c), grid, v, mode);
  }
  std::vector<double> cmq(mach.size() * aoa.size(), -300.0), cx(mach.size() * aoa.size());
  for (std::size_t i = 0; i < cx.size(); ++i) cx[i] = -0.3 - 0.01 * static_cast<double>(i % 4);
  nol.coefficients[kNolCmq].table = std::make_shared<const Table>("cmq", std::vector{mach, aoa}, cmq);
  nol.coefficients[kNolCx].table = std::make_shared<const Table>("cx", std::vector{mach, aoa}, cx);
  nol.coefficients[kNolClp].table.reset();
  nol.coefficients[kNolClp].constant = T(-20.0);
  ReportInitialConditions<T> ic{T(10.0), T(700.0), T(90.0 * units::kDegToRad),
                                T(10.0 * units::kDegToRad), T(0.8), T(-1.2), T(0.0),
                                T(2.0 * units::kDegToRad), T(0.0), Vec3<T>(T(100.0), T(0.0), T(0.0))};
  s.initial_state = CalcReportInitialState(s.model, ic, T(0.0));
  return s;
}

}  // namespace sixdof::testing
