// The right-hand side's shortcuts (issue #16, item 2) leave a trajectory unchanged to 1e-12:
// the driver's evaluation (ConditionDetail::kDynamics: only the angles the model reads,
// latitude and longitude left out, shared table searches, no wind term without wind) against
// the full flight condition of the outputs (every angle), integrated with the same fixed RK4
// steps over 2 s of a table-model flight with wind and 30 s of a constant-coefficient flight
// without.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rhs_test_models.h"
#include "sixdof/dynamics/dynamics.h"

namespace sixdof {
namespace {

StateVector<double> Rhs(const Model<double>& m, double t, const StateVector<double>& y, bool full) {
  FlightCondition<double> fc;
  return CalcTimeDerivatives<double>(m, t, y, full ? &fc : nullptr, nullptr, AeroSwitch::kOn);
}

StateVector<double> Fly(const Scenario<double>& s, double t_end, double h, bool full) {
  StateVector<double> y = s.initial_state;
  for (double t = 0.0; t < t_end - 0.5 * h; t += h) {
    const StateVector<double> k1 = Rhs(s.model, t, y, full);
    const StateVector<double> k2 = Rhs(s.model, t + 0.5 * h, y + 0.5 * h * k1, full);
    const StateVector<double> k3 = Rhs(s.model, t + 0.5 * h, y + 0.5 * h * k2, full);
    const StateVector<double> k4 = Rhs(s.model, t + h, y + h * k3, full);
    y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y;
}

double WorstRelativeDifference(const StateVector<double>& a, const StateVector<double>& b) {
  double worst = 0.0;
  for (int i = 0; i < kStateSize; ++i) {
    const double scale = std::max({std::fabs(a(i)), std::fabs(b(i)), 1e-3});
    worst = std::max(worst, std::fabs(a(i) - b(i)) / scale);
  }
  return worst;
}

TEST(RhsFastPathTest, TableModelWithWindTrajectoryUnchanged) {
  const Scenario<double> s = testing::TableModelWithWind<double>();
  const double d = WorstRelativeDifference(Fly(s, 2.0, 1e-3, false), Fly(s, 2.0, 1e-3, true));
  std::printf("[ rhs ] table model with wind, 2 s: worst relative state difference %.2e\n", d);
  EXPECT_LT(d, 1e-12);
}

TEST(RhsFastPathTest, ConstantModelTrajectoryUnchanged) {
  Scenario<double> s = testing::TableModelWithWind<double>();
  s.model.wind = WindModel();
  s.model.aero.kind = AeroKind::kConstant;
  s.model.aero.constant.reference_area_m2 = 0.01;
  s.model.aero.constant.drag_coefficient = 0.3;
  const double d = WorstRelativeDifference(Fly(s, 30.0, 0.01, false), Fly(s, 30.0, 0.01, true));
  std::printf("[ rhs ] constant model, 30 s: worst relative state difference %.2e\n", d);
  EXPECT_LT(d, 1e-12);
}

}  // namespace
}  // namespace sixdof
