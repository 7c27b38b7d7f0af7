// The step controllers of the driver (simulation/step_controller.h): DOPRI5's acceptance,
// shrinking and growth limits, the end of the run at t_t, the underflow checks, and Hairer's
// starting step against its closed form on y' = -y.

#include "simulation/step_controller.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sixdof {
namespace {

IntegratorOptions Options() {
  IntegratorOptions o;
  o.relative_tolerance = 1e-6;
  o.absolute_tolerance = 1e-6;
  o.min_step_s = 1e-12;
  return o;
}

/// A proposal from t that must succeed.
template <typename Controller>
StepProposal MustPropose(Controller& c, double t, double t_end) {
  StepProposal p;
  StepFailure failure;
  EXPECT_TRUE(c.Propose(t, t_end, &p, &failure)) << failure.message;
  return p;
}

/// Proposes from 0 (t_end far away) and returns the step.
double Propose(Dopri5Controller& c) { return MustPropose(c, 0.0, 100.0).h; }

TEST(Dopri5ControllerTest, RejectsAboveOneAndShrinksByTheFifthRootWithinLimits) {
  const IntegratorOptions o = Options();
  Dopri5Controller c(o);
  c.Start(1.0);
  EXPECT_EQ(Propose(c), 1.0);
  EXPECT_FALSE(c.Accept(2.0));
  EXPECT_DOUBLE_EQ(c.h(), 0.9 * std::pow(2.0, -0.2));  // 0.78
  EXPECT_FALSE(c.Accept(1e9));
  EXPECT_DOUBLE_EQ(c.h(), 0.9 * std::pow(2.0, -0.2) * 0.2);  // shrink at most 5x
  const double h = c.h();
  EXPECT_FALSE(c.Accept(std::nan("")));  // a non-finite estimate: a quarter
  EXPECT_DOUBLE_EQ(c.h(), 0.25 * h);
  EXPECT_TRUE(c.Accept(1.0));  // 1 still accepts
}

TEST(Dopri5ControllerTest, GrowsAtMostFiveTimesAndNotAtAllRightAfterARejection) {
  const IntegratorOptions o = Options();
  Dopri5Controller c(o);
  c.Start(1.0);
  ASSERT_TRUE(c.Accept(0.0));
  c.Grow();
  EXPECT_EQ(c.h(), 5.0);  // err = 0: the largest growth
  ASSERT_TRUE(c.Accept(0.5));
  c.Grow();
  EXPECT_DOUBLE_EQ(c.h(), 5.0 * 0.9 * std::pow(0.5, -0.2));
  c.Start(1.0);
  ASSERT_FALSE(c.Accept(3.0));
  const double shrunk = c.h();
  Propose(c);
  ASSERT_TRUE(c.Accept(1e-12));  // would grow 5x, but a rejection came just before
  c.Grow();
  EXPECT_EQ(c.h(), shrunk);
  ASSERT_TRUE(c.Accept(1e-12));  // the next growth is free again
  c.Grow();
  EXPECT_EQ(c.h(), 5.0 * shrunk);
}

TEST(Dopri5ControllerTest, ClampsToMaxStepAndEndsTheLastStepExactlyAtTheFinalTime) {
  IntegratorOptions o = Options();
  o.max_step_s = 0.3;
  Dopri5Controller c(o);
  c.Start(1.0);
  EXPECT_EQ(MustPropose(c, 0.0, 10.0).h, 0.3);
  EXPECT_FALSE(MustPropose(c, 0.0, 10.0).last);
  const StepProposal last = MustPropose(c, 9.8, 10.0);  // 10.1 > 10: shortened
  EXPECT_TRUE(last.last);
  EXPECT_DOUBLE_EQ(last.h, 10.0 - 9.8);
  c.Start(0.3);
  EXPECT_TRUE(MustPropose(c, 10.0 - 0.3 - 1e-13, 10.0).last);  // a sliver would remain
}

TEST(Dopri5ControllerTest, StepsBelowMinStepOrBelowTheResolutionOfTimeAreUnderflows) {
  IntegratorOptions o = Options();
  o.min_step_s = 1e-3;
  Dopri5Controller c(o);
  c.Start(1e-4);
  StepProposal p;
  StepFailure failure;
  EXPECT_FALSE(c.Propose(0.0, 10.0, &p, &failure));
  EXPECT_EQ(failure.status, SimulationStatus::kStepUnderflow);
  EXPECT_NE(failure.message.find("below min_step_s"), std::string::npos) << failure.message;
  c.Start(1e-4);
  EXPECT_TRUE(c.Propose(10.0 - 1e-4, 10.0, &p, &failure));  // the last step is exempt
  c.Start(2e-3);
  ASSERT_TRUE(c.Propose(0.0, 10.0, &p, &failure));
  ASSERT_FALSE(c.Accept(1e9));  // shrunk to 4e-4 < min_step_s
  EXPECT_FALSE(c.Propose(0.0, 10.0, &p, &failure));
  EXPECT_NE(failure.message.find("error control needs"), std::string::npos) << failure.message;
  Dopri5Controller d(Options());
  d.Start(0.5);
  EXPECT_FALSE(d.Propose(1e16, 2e16, &p, &failure));  // 1e16 + 0.5 == 1e16
  EXPECT_EQ(failure.status, SimulationStatus::kStepUnderflow);
  EXPECT_NE(failure.message.find("does not advance t"), std::string::npos) << failure.message;
}

// Issue #15 item 3: at t = 1e16 s the final time 1e16 + 10 s lies within the last-step
// margin 1e-13 |t_t| = 1000 s, so every proposal used to snap back to the whole remainder and
// a rejected last step was retried unchanged forever. The retry takes the shrunk step.
TEST(Dopri5ControllerTest, ARejectedLastStepIsRetriedShorterEvenWithinTheEndMargin) {
  Dopri5Controller c(Options());
  const double t = 1e16, t_end = 1e16 + 10.0;
  c.Start(1.0);
  StepProposal p;
  StepFailure failure;
  ASSERT_TRUE(c.Propose(t, t_end, &p, &failure));
  ASSERT_TRUE(p.last);
  ASSERT_EQ(p.h, 10.0);
  ASSERT_FALSE(c.Accept(1e9));  // h = 2
  ASSERT_TRUE(c.Propose(t, t_end, &p, &failure));
  EXPECT_FALSE(p.last);
  EXPECT_EQ(p.h, 2.0);
  ASSERT_FALSE(c.Accept(1e9));  // h = 0.4: below the resolution of t (2 s)
  EXPECT_FALSE(c.Propose(t, t_end, &p, &failure));
  EXPECT_NE(failure.message.find("does not advance t"), std::string::npos) << failure.message;
}

TEST(FixedStepControllerTest, KeepsItsStepEndsAtTheFinalTimeAndNeedsTimeToAdvance) {
  IntegratorOptions o = Options();
  FixedStepController c(o);
  c.Start(0.25);
  EXPECT_EQ(MustPropose(c, 0.0, 1.0).h, 0.25);
  EXPECT_TRUE(c.Accept(1e9));  // no error control
  c.Grow();
  const StepProposal last = MustPropose(c, 0.9, 1.0);
  EXPECT_TRUE(last.last);
  EXPECT_DOUBLE_EQ(last.h, 0.1);
  c.Start(0.25);
  StepProposal p;
  StepFailure failure;
  EXPECT_FALSE(c.Propose(1e17, 2e17, &p, &failure));
  EXPECT_EQ(failure.status, SimulationStatus::kStepUnderflow);
}

// y' = -y, y0 = 1, rtol = atol = 1e-6: d0 = d1 = 1/sc (sc = 2e-6), h0 = 0.01 d0/d1 = 0.01;
// y1 = 0.99, f1 = -0.99, d2 = |f1 - f0| / sc / h0 = 1/sc; h = min(100 h0, (0.01 sc)^(1/5)).
TEST(HairerInitialStepTest, MatchesTheClosedFormOnExponentialDecay) {
  using V1 = Eigen::Matrix<double, 1, 1>;
  int evaluations = 0;
  const auto rhs = [&](double, const V1& y) {
    ++evaluations;
    return V1(-y(0));
  };
  const IntegratorOptions o = Options();
  const V1 y0(1.0);
  const double h = HairerInitialStep<double, 1>(rhs, 0.0, y0, V1(-1.0), o, 10.0);
  EXPECT_NEAR(h, std::pow(0.01 * 2e-6, 0.2), 1e-15);  // 0.0289
  EXPECT_EQ(evaluations, 1);
  IntegratorOptions capped = o;
  capped.max_step_s = 0.01;
  EXPECT_EQ((HairerInitialStep<double, 1>(rhs, 0.0, y0, V1(-1.0), capped, 10.0)), 0.01);
}

}  // namespace
}  // namespace sixdof
