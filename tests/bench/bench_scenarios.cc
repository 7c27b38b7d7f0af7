#include "bench/bench_scenarios.h"

#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/initial_state.h"

namespace sixdof::bench {

constexpr double kFt = units::kFootToMeter;

template <typename T>
Scenario<T> Case9() {
  Scenario<T> s;
  s.model.earth = EarthModel::Wgs84(7.292115e-5);
  s.model.mass = {T(14.593902937206364), Vec3<T>::Constant(T(3.6 * units::kSlugFt2ToKgM2))};
  s.model.aero.constant.reference_area_m2 = T(0.1963495 * kFt * kFt);
  s.model.aero.constant.drag_coefficient = T(0.1);
  GeodeticInitialConditions<T> ic{{T(0), T(0), T(0)}, Vec3<T>(T(0), T(1000 * kFt), T(-1000 * kFt)),
                                  T(units::kPi / 2), T(0), T(0), Vec3<T>::Zero(), true};
  s.initial_state = CalcGeodeticInitialState(s.model, ic, T(0));
  s.termination.time_s = 30.0;
  return s;
}

template <typename T>
Scenario<T> FullTableVehicle(BodyAxes axes, double spin_radps) {
  Scenario<T> s;
  s.model.earth = EarthModel::Wgs84(7.292115e-5);
  s.model.body_axes = axes;
  s.model.mass = {T(1.6), Vec3<T>(T(1.8e-4), T(1.2e-2), T(1.2e-2))};
  AeroModel<T>& aero = s.model.aero;
  aero.kind = AeroKind::kNol;
  aero.nol.reference_area_m2 = T(7.0686e-4);
  aero.nol.reference_length_m = T(0.03);
  aero.nol.fin_cant_rad = T(0.01);
  aero.nol.asymmetry_a_rad = T(0.002);
  aero.nol.roll_symmetry = RollSymmetry::k90;
  const std::vector<double> mach = {0.8, 1.1, 1.5, 2.0, 2.5, 3.0, 3.5, 4.3};
  const std::vector<double> aoa = {0, 2, 4, 8, 12, 20};
  const std::vector<double> roll = {0, 15, 30, 45, 60, 75, 90};
  for (int c = 0; c < kNumNolCoefficients; ++c) {
    std::vector<std::vector<double>> grid = {mach, aoa};
    if (NolCoefficientIsRollDependent(c)) grid.push_back(roll);
    std::size_t n = 1;
    for (const auto& g : grid) n *= g.size();
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = 0.01 * std::sin(0.37 * static_cast<double>(i + c));
    aero.nol.coefficients[static_cast<std::size_t>(c)].table =
        std::make_shared<const Table>(NolCoefficientName(c), grid, values);
  }
  // Physically sensible values where they matter for the motion.
  aero.nol.coefficients[kNolCmq].table.reset();
  aero.nol.coefficients[kNolCmq].constant = T(-300.0);
  aero.nol.coefficients[kNolClp].table.reset();
  aero.nol.coefficients[kNolClp].constant = T(-20.0);
  ReportInitialConditions<T> ic{T(10.0), T(700.0), T(90.0 * units::kDegToRad), T(10.0 * units::kDegToRad),
                                T(0.8), T(-1.2), T(0.0), T(2.0 * units::kDegToRad), T(0.0),
                                Vec3<T>(T(spin_radps), T(0.0), T(0.0))};
  s.initial_state = CalcReportInitialState(s.model, ic, T(0.0));
  s.integrator.relative_tolerance = 1e-9;
  s.integrator.absolute_tolerance = 1e-9;
  s.termination.time_s = 1.0;
  return s;
}

template <typename T>
StateVector<T> Seeded(const StateVector<T>& y, int first) {
  StateVector<T> out = y;
  if constexpr (!std::is_same_v<T, double>) {
    for (int k = 0; k < kJetSize; ++k) out(first + k).v[k] = 1.0;
  }
  return out;
}

template Scenario<double> Case9<double>();
template Scenario<Jet> Case9<Jet>();
template Scenario<double> FullTableVehicle<double>(BodyAxes, double);
template Scenario<Jet> FullTableVehicle<Jet>(BodyAxes, double);
template StateVector<double> Seeded<double>(const StateVector<double>&, int);
template StateVector<Jet> Seeded<Jet>(const StateVector<Jet>&, int);

}  // namespace sixdof::bench
