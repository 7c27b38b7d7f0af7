// The right-hand side's shortcuts (issue #16, item 2) leave a trajectory unchanged to 1e-12:
// the driver's evaluation (ConditionDetail::kDynamics: only the angles the model reads,
// latitude and longitude left out, shared table searches, no wind term, local axes and
// v_earth_N without wind, the geodetic height from one Bowring pass instead of two) against
// the full flight condition of the outputs (every angle, two passes), integrated with the same
// fixed RK4 steps over 2 s of a table-model flight with wind and without, and 30 s of a
// constant-coefficient flight without; the difference measured as the work-precision study
// measures error (support/state_error.h).

#include <gtest/gtest.h>

#include <cmath>

#include "rhs_test_models.h"
#include "sixdof/dynamics/dynamics.h"
#include "support/state_error.h"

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

/// The fast and the full evaluation fly the same trajectory to 1e-12 (the difference of their
/// final states as support/state_error.h measures it).
void ExpectSameTrajectory(const Scenario<double>& s, double t_end, double h, const char* what) {
  const double d = testing::FinalStateError(Fly(s, t_end, h, false), Fly(s, t_end, h, true),
                                            s.initial_state);
  std::printf("[ rhs ] %s: final-state difference %.2e\n", what, d);
  EXPECT_LT(d, 1e-12) << what;
}

TEST(RhsFastPathTest, TableModelWithWindTrajectoryUnchanged) {
  ExpectSameTrajectory(testing::TableModelWithWind<double>(), 2.0, 1e-3,
                       "table model with wind, 2 s");
}

TEST(RhsFastPathTest, TableModelWithoutWindTrajectoryUnchanged) {
  Scenario<double> s = testing::TableModelWithWind<double>();
  s.model.wind = WindModel();
  ExpectSameTrajectory(s, 2.0, 1e-3, "table model without wind, 2 s");
}

TEST(RhsFastPathTest, ConstantModelTrajectoryUnchanged) {
  Scenario<double> s = testing::TableModelWithWind<double>();
  s.model.wind = WindModel();
  s.model.aero.kind = AeroKind::kConstant;
  s.model.aero.constant.reference_area_m2 = 0.01;
  s.model.aero.constant.drag_coefficient = 0.3;
  ExpectSameTrajectory(s, 30.0, 0.01, "constant model, 30 s");
}

}  // namespace
}  // namespace sixdof
