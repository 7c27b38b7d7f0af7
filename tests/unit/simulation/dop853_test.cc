// DOP853 (simulation/dop853_step.h): observed order 8 on y'' = -y, 7th-order dense output,
// its end conditions, the error estimate's order, a whole simulation in double and Jet, and its
// Jet derivatives against central differences.

#include <gtest/gtest.h>

#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/simulation/simulate.h"
#include "simulation/dop853_step.h"
#include "unit/dynamics/rhs_test_models.h"

namespace sixdof {
namespace {

using V2 = Eigen::Matrix<double, 2, 1>;

V2 Oscillator(double /*t*/, const V2& y) { return V2(y(1), -y(0)); }

using Stages = Dop853Dense<double, 2, V2 (&)(double, const V2&)>;

/// One accepted step with its (pending) dense output; `stages` must outlive the result's use.
Dopri5Result<double, 2> OneStep(double h, Stages* stages) {
  const V2 y(1.0, 0.0);
  Dopri5Result<double, 2> r;
  AttemptDop853Step<double, 2>(Oscillator, 0.0, y, Oscillator(0.0, y), h, 1.0, 1.0, &r, stages);
  FinishDop853Step(&r, stages);
  return r;
}

double GlobalError(int steps, double t_end) {
  const double h = t_end / steps;
  V2 y(1.0, 0.0);
  V2 f = Oscillator(0.0, y);
  Stages stages;
  for (int i = 0; i < steps; ++i) {
    Dopri5Result<double, 2> r;
    AttemptDop853Step<double, 2>(Oscillator, i * h, y, f, h, 1.0, 1.0, &r, &stages);
    FinishDop853Step(&r, &stages);
    y = r.y_new;
    f = r.f_new;
  }
  return (y - V2(std::cos(t_end), -std::sin(t_end))).norm();
}

// Steps of 1 and 0.5 over 10 time units: errors 1e-5 .. 1e-8, far from round-off.
TEST(Dop853Test, IsEighthOrder) {
  const double e10 = GlobalError(10, 10.0), e20 = GlobalError(20, 10.0), e40 = GlobalError(40, 10.0);
  std::printf("[ dop853 ] global errors %.3e %.3e %.3e: orders %.2f %.2f\n", e10, e20, e40,
              std::log2(e10 / e20), std::log2(e20 / e40));
  EXPECT_NEAR(std::log2(e10 / e20), 8.0, 0.3);
  EXPECT_NEAR(std::log2(e20 / e40), 8.0, 0.3);
}

TEST(Dop853Test, DenseOutputIsSeventhOrder) {
  // One step from t = 0: the interpolant's local error inside the step is O(h^8).
  const auto error_at = [](double h, double fraction) {
    Stages stages;
    const Dopri5Result<double, 2> r = OneStep(h, &stages);
    const double t = fraction * h;
    return (r.dense.Evaluate(t) - V2(std::cos(t), -std::sin(t))).norm();
  };
  for (const double fraction : {0.37, 0.81}) {
    const double order = std::log2(error_at(1.0, fraction) / error_at(0.5, fraction));
    std::printf("[ dop853 ] dense output at %.2f h: local order %.2f\n", fraction, order);
    EXPECT_NEAR(order, 8.0, 0.4);
  }
}

TEST(Dop853Test, DenseOutputMatchesTheStepAtItsEnds) {
  const double h = 0.3;
  Stages stages;
  const Dopri5Result<double, 2> r = OneStep(h, &stages);
  const V2 y0(1.0, 0.0);
  EXPECT_NE(r.dense.pending, nullptr);  // completed on first use
  EXPECT_NEAR((r.dense.Evaluate(0.0) - y0).norm(), 0.0, 1e-16);
  EXPECT_EQ(r.dense.pending, nullptr);
  EXPECT_TRUE(r.dense.seventh_order);
  EXPECT_NEAR((r.dense.Evaluate(0.0) - y0).norm(), 0.0, 1e-16);
  EXPECT_NEAR((r.dense.Evaluate(h) - r.y_new).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.dense.EvaluateDerivative(0.0) - Oscillator(0.0, y0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((r.dense.EvaluateDerivative(h) - r.f_new).norm(), 0.0, 1e-14);
  // The derivative of the interpolant against a central difference of it, mid-step.
  const double t = 0.45 * h, d = 1e-5;
  const V2 fd = (r.dense.Evaluate(t + d) - r.dense.Evaluate(t - d)) / (2.0 * d);
  EXPECT_NEAR((r.dense.EvaluateDerivative(t) - fd).norm(), 0.0, 1e-9);
}

TEST(Dop853Test, ErrorEstimateShrinksWithTheStep) {
  // The estimate blends the 5th- and 3rd-order differences (E5 / sqrt(E5 + 0.01 E3)): it
  // falls at least like h^6 per step once E5 dominates.
  Stages a, b;
  const double ratio = OneStep(0.4, &a).error_norm / OneStep(0.2, &b).error_norm;
  EXPECT_GT(std::log2(ratio), 5.5);
}

/// The test vehicle with constant coefficients (a smooth right-hand side: the table model's
/// kinks make borderline step rejections, where double and Jet may round to different sides).
template <typename T>
Scenario<T> SmoothVehicle() {
  Scenario<T> s = testing::TableModelWithWind<T>();
  ConstantAero<T>& c = s.model.aero.constant;
  s.model.aero.kind = AeroKind::kConstant;
  c.reference_area_m2 = T(7.0686e-4);
  c.reference_length_m = Vec3<T>::Constant(T(0.03));
  c.drag_coefficient = T(0.3);
  c.normal_force_slope_per_rad = T(8.0);
  c.pitching_moment_slope_per_rad = T(-12.0);
  c.damping_per_rad = Vec3<T>(T(-20.0), T(-300.0), T(-300.0));
  return s;
}

TEST(Dop853Test, DoubleAndJetSimulationsAgree) {
  Scenario<double> sd = SmoothVehicle<double>();
  Scenario<Jet> sj = SmoothVehicle<Jet>();
  for (int k = 0; k < kJetSize; ++k) sj.initial_state(3 + k).v[k] = 1.0;
  for (auto* o : {&sd.integrator, &sj.integrator}) {
    o->method = IntegratorMethod::kDop853;
    o->relative_tolerance = o->absolute_tolerance = 1e-10;
  }
  sd.termination.time_s = sj.termination.time_s = 1.0;
  const SimulationResult<double> rd = Simulate(sd);
  const SimulationResult<Jet> rj = Simulate(sj);
  ASSERT_TRUE(rd.ok()) << rd.message;
  ASSERT_TRUE(rj.ok()) << rj.message;
  EXPECT_EQ(rd.stats.steps, rj.stats.steps);
  EXPECT_EQ(rd.samples.size(), rj.samples.size());
  const auto& yd = rd.final_sample().state;
  const auto& yj = rj.final_sample().state;
  for (int i = 0; i < kStateSize; ++i) {
    // Jet arithmetic rounds differently (division through a reciprocal): round-off, carried
    // through 1 s of flight.
    EXPECT_NEAR(Value(yj(i)), yd(i), 1e-10 * std::max(1.0, std::fabs(yd(i)))) << "state " << i;
  }
}

// AD against central differences: the derivative of the final state with respect to the
// initial velocity (three seeds) from one Jet run equals the central difference of double runs.
// Step sizes follow the value parts only, so the Jet differentiates the discrete map with its
// step sequence frozen, while the double runs' steps move with the perturbation. Measured
// largest |AD - FD| (scaled by max(1, |FD|)): 4.3e-7 at d = 0.01 m/s (the moving steps, ~1/d),
// 1.1e-7 at d = 0.05, 1.7e-6 at d = 0.2 (truncation, ~d^2); tolerance 1e-6 at d = 0.05.
TEST(Dop853Test, JetDerivativesMatchCentralDifferences) {
  const auto with_dop853 = [](auto s) {
    s.integrator.method = IntegratorMethod::kDop853;
    s.integrator.relative_tolerance = s.integrator.absolute_tolerance = 1e-12;
    s.termination.time_s = 1.0;
    return s;
  };
  Scenario<Jet> sj = with_dop853(SmoothVehicle<Jet>());
  for (int k = 0; k < 3; ++k) sj.initial_state(3 + k).v[k] = 1.0;
  const SimulationResult<Jet> rj = Simulate(sj);
  ASSERT_TRUE(rj.ok()) << rj.message;
  const Scenario<double> base = with_dop853(SmoothVehicle<double>());
  const double d = 0.05;
  for (int k = 0; k < 3; ++k) {
    Scenario<double> plus = base, minus = base;
    plus.initial_state(3 + k) += d;
    minus.initial_state(3 + k) -= d;
    const SimulationResult<double> rp = Simulate(plus), rm = Simulate(minus);
    ASSERT_TRUE(rp.ok() && rm.ok());
    for (int i = 0; i < kStateSize; ++i) {
      const double fd = (rp.final_sample().state(i) - rm.final_sample().state(i)) / (2.0 * d);
      const double ad = rj.final_sample().state(i).v[k];
      EXPECT_NEAR(ad, fd, 1e-6 * std::max(1.0, std::fabs(fd))) << "state " << i << ", seed " << k;
    }
  }
}

TEST(Dop853Test, DenseOutputCostsOnlyWhereItIsUsed) {
  // Without samples: 11 stages + f at the corrected point per step (+ the start and Hairer's
  // starting step); with a sample in every step also f at the uncorrected point and stages
  // 14-16.
  Scenario<double> s = SmoothVehicle<double>();
  s.integrator.method = IntegratorMethod::kDop853;
  s.termination.time_s = 1.0;
  s.output.every_s = 0.0;
  const SimulationResult<double> bare = Simulate(s);
  ASSERT_TRUE(bare.ok()) << bare.message;
  EXPECT_EQ(bare.stats.rhs_evaluations, 12 * bare.stats.steps + 11 * bare.stats.rejected_steps + 2);
  s.output.every_s = 1e-4;  // a sample in every step
  const SimulationResult<double> sampled = Simulate(s);
  EXPECT_EQ(sampled.stats.steps, bare.stats.steps);
  EXPECT_EQ(sampled.stats.rhs_evaluations, bare.stats.rhs_evaluations + 4 * bare.stats.steps);
}

TEST(Dop853Test, NeedsFewerStepsThanDopri5AtTightTolerance) {
  Scenario<double> s = SmoothVehicle<double>();
  s.termination.time_s = 1.0;
  s.integrator.relative_tolerance = s.integrator.absolute_tolerance = 1e-11;
  const long dopri5 = Simulate(s).stats.steps;
  s.integrator.method = IntegratorMethod::kDop853;
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok()) << r.message;
  std::printf("[ dop853 ] steps at 1e-11: DOPRI5 %ld, DOP853 %ld\n", dopri5, r.stats.steps);
  EXPECT_LT(r.stats.steps, dopri5);
}

}  // namespace
}  // namespace sixdof
