// The fit's Jacobian: ceres::DynamicAutoDiffCostFunction<FlightResidual, 4> through
// Simulate<Jet> (in passes of four parameters) against central finite differences of the
// double residuals; and the residual function itself (angle wrapping, robust transform).

#include <gtest/gtest.h>

#include <ceres/dynamic_autodiff_cost_function.h>

#include <cmath>
#include <iostream>

#include "sixdof/core/scalar.h"
#include "sixdof/identification/observation_model.h"
#include "unit/identification/fit_test_support.h"

namespace sixdof::testing {
namespace {

TEST(FitJacobian, AutomaticDerivativesMatchCentralDifferences) {
  // 7 parameters: two Jet passes of 4 (the second with 3). Tight integration so that the
  // finite differences are not dominated by step-size changes. (altitude_m is left out: its
  // geodetic conversion from 6.4e6 m ECI coordinates carries ~1e-8 m of round-off, which the
  // differences would amplify; the derivative itself is that of the computation.)
  const ProblemSpec shot = CheapShot(1e-12);
  const FitFlight flight =
      SyntheticFlight(shot, {"aoa_deg", "sideslip_deg", "range_latitudinal_m", "velocity_down_mps", "mach"},
                      {0.05, 0.05, 0.0015, 0.01, 1e-4}, 0.006, 0.006, 3);
  const FlightObservations obs = MakeFlightObservations(flight);
  const std::vector<std::vector<std::string>> paths = {
      {"aero.drag_coefficient"}, {"aero.normal_force_slope_per_rad"},
      {"aero.pitching_moment_slope_per_rad"}, {"aero.pitch_damping_per_rad", "aero.yaw_damping_per_rad"},
      {"initial.pitch_deg"}, {"initial.q_radps"}, {"initial.velocity_east_mps"}};
  const std::vector<double> values = {0.484, 10.52, -18.904, -306.5, 0.2, 6.0, 808.2};
  const std::vector<double> steps = {1e-4, 1e-3, 1e-3, 1e-2, 1e-4, 1e-4, 1e-3};
  std::vector<ParameterMap> maps(values.size());
  std::vector<const ParameterMap*> map_pointers;
  for (std::size_t i = 0; i < values.size(); ++i) {
    maps[i].offset = values[i];
    map_pointers.push_back(&maps[i]);
  }
  EvaluationLog log(nullptr);
  std::vector<StudyParameter> parameters;
  for (const auto& p : paths) parameters.push_back({p.front(), p});
  const Evaluator evaluator = MakeFlightEvaluator(flight.problem, ParameterSpace(parameters), obs.times_s);
  auto* functor = new FlightResidual(&flight, &evaluator, map_pointers, &obs, RobustLoss::kNone, 3.0, &log);
  ceres::DynamicAutoDiffCostFunction<FlightResidual, kJetSize> cost(functor);
  for (std::size_t i = 0; i < values.size(); ++i) cost.AddParameterBlock(1);
  const int m = functor->num_residuals();
  cost.SetNumResiduals(m);

  std::vector<double> x(values.size(), 0.0);
  std::vector<const double*> blocks;
  for (double& xi : x) blocks.push_back(&xi);
  std::vector<double> residuals(static_cast<std::size_t>(m));
  std::vector<std::vector<double>> jac(values.size(), std::vector<double>(static_cast<std::size_t>(m)));
  std::vector<double*> jac_pointers;
  for (auto& column : jac) jac_pointers.push_back(column.data());
  ASSERT_TRUE(cost.Evaluate(blocks.data(), residuals.data(), jac_pointers.data()));
  const long simulations_ad = log.simulations();
  EXPECT_EQ(simulations_ad, 2);  // ceil(7 / 4) Jet simulations for the whole Jacobian

  double worst = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::vector<double> plus(static_cast<std::size_t>(m)), minus(static_cast<std::size_t>(m));
    std::vector<double> xp = x, xm = x;
    xp[i] += steps[i];
    xm[i] -= steps[i];
    std::vector<const double*> bp, bm;
    for (std::size_t k = 0; k < x.size(); ++k) {
      bp.push_back(&xp[k]);
      bm.push_back(&xm[k]);
    }
    ASSERT_TRUE((*functor)(bp.data(), plus.data()));
    ASSERT_TRUE((*functor)(bm.data(), minus.data()));
    double column_max = 0.0, diff_max = 0.0;
    for (int r = 0; r < m; ++r) {
      const double fd = (plus[static_cast<std::size_t>(r)] - minus[static_cast<std::size_t>(r)]) / (2.0 * steps[i]);
      column_max = std::max(column_max, std::abs(jac[i][static_cast<std::size_t>(r)]));
      diff_max = std::max(diff_max, std::abs(fd - jac[i][static_cast<std::size_t>(r)]));
    }
    const double relative = diff_max / column_max;
    worst = std::max(worst, relative);
    std::cout << paths[i].front() << ": max |AD - FD| / max |AD| = " << relative << "\n";
    EXPECT_LT(relative, 1e-5) << paths[i].front();
  }
  std::cout << "worst relative AD-FD difference over " << m << " residuals: " << worst << "\n";
}

TEST(FitJacobian, AnglesAreComparedModulo360AndTheRobustTransformKeepsTheCost) {
  Observation o;
  o.measured = 359.5;
  o.sigma = 0.5;
  EXPECT_DOUBLE_EQ(NormalizedResidual(0.5, o, true, RobustLoss::kNone, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(NormalizedResidual(0.5, o, false, RobustLoss::kNone, 1.0), -718.0);
  o.measured = 0.0;
  o.sigma = 1.0;
  for (double r : {0.0, 0.3, 1.9, 2.1, 7.0, -5.0}) {
    const double a = 2.0;
    const double s = r * r;
    const double huber = s <= a * a ? s : 2.0 * a * std::sqrt(s) - a * a;
    const double cauchy = a * a * std::log1p(s / (a * a));
    const double h = NormalizedResidual(r, o, false, RobustLoss::kHuber, a);
    const double c = NormalizedResidual(r, o, false, RobustLoss::kCauchy, a);
    EXPECT_NEAR(h * h, huber, 1e-12) << r;
    EXPECT_NEAR(c * c, cauchy, 1e-12) << r;
    EXPECT_GE(h * r, 0.0);
    EXPECT_GE(c * r, 0.0);
  }
  // Derivatives are finite at zero and continuous at the Huber corner.
  Jet zero(0.0, 0);
  EXPECT_NEAR(NormalizedResidual(zero, o, false, RobustLoss::kCauchy, 2.0).v[0], 1.0, 1e-12);
  EXPECT_NEAR(NormalizedResidual(Jet(2.0 + 1e-9, 0), o, false, RobustLoss::kHuber, 2.0).v[0], 1.0, 1e-6);
}

}  // namespace
}  // namespace sixdof::testing
