// Torque-free invariants, rolling vs non-rolling axes, and the Jet path through a whole
// simulation (double-vs-Jet agreement and AD vs central finite differences).

#include "sixdof/dynamics/dynamics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sixdof/core/scalar.h"
#include "sixdof/core/units.h"
#include "sixdof/dynamics/initial_state.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"

namespace sixdof {
namespace {

constexpr double kFt = units::kFootToMeter;
constexpr double kSlugFt2 = units::kSlugFt2ToKgM2;

/// NESC case 2: the brick tumbling without aerodynamic moments at 30000 ft.
template <typename T>
Scenario<T> TumblingBrick(double tolerance) {
  Scenario<T> s;
  s.model.earth = EarthModel::Wgs84(7.292115e-5);
  s.model.mass = {T(0.155404754 * units::kSlugToKilogram),
                  Vec3<T>(T(0.00189422 * kSlugFt2), T(0.006211019 * kSlugFt2), T(0.007194665 * kSlugFt2))};
  GeodeticInitialConditions<T> ic{{T(0), T(0), T(30000 * kFt)}, Vec3<T>::Zero(), T(0), T(0), T(0),
                                  Vec3<T>(T(10 * units::kDegToRad), T(20 * units::kDegToRad),
                                          T(30 * units::kDegToRad)),
                                  false};
  s.initial_state = CalcGeodeticInitialState(s.model, ic, T(0));
  s.integrator.relative_tolerance = tolerance;
  s.integrator.absolute_tolerance = tolerance;
  s.termination.time_s = 30.0;
  s.output.every_s = 1.0;
  return s;
}

TEST(DynamicsTest, TorqueFreeTumbleConservesMomentumAndEnergy) {
  // Case 2 at tight tolerance: |H_I| and T_rot are invariants of Euler's equations. DOPRI5 at
  // 1e-13 keeps them to ~1e-12 over 30 s; the issue asks for 1e-10 relative.
  const Scenario<double> s = TumblingBrick<double>(1e-13);
  const SimulationResult<double> r = Simulate(s);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec3<double>& inertia = s.model.mass.inertia_kgm2;
  const auto invariants = [&](const StateVector<double>& y) {
    const Vec3<double> w = RatesB(y);
    const Vec3<double> h_I = AttitudeR_IB(y) * inertia.cwiseProduct(w);
    return std::make_pair(h_I, 0.5 * w.dot(inertia.cwiseProduct(w)));
  };
  const auto [h0, e0] = invariants(s.initial_state);
  for (const auto& sample : r.samples) {
    const auto [h, e] = invariants(sample.state);
    EXPECT_LT((h - h0).norm() / h0.norm(), 1e-10) << sample.time_s;
    EXPECT_LT(std::abs(e - e0) / e0, 1e-10) << sample.time_s;
  }
}

TEST(DynamicsTest, DoubleAndJetTakeTheSameStepsAndValues) {
  const Scenario<double> sd = TumblingBrick<double>(1e-10);
  const Scenario<Jet> sj = TumblingBrick<Jet>(1e-10);
  const SimulationResult<double> rd = Simulate(sd);
  const SimulationResult<Jet> rj = Simulate(sj);
  ASSERT_EQ(rd.stats.steps, rj.stats.steps);
  ASSERT_EQ(rd.stats.rejected_steps, rj.stats.rejected_steps);
  ASSERT_EQ(rd.samples.size(), rj.samples.size());
  // Jet's operators round differently from plain double expressions (e.g. in division and
  // sqrt), so values agree to round-off accumulated over the run, not bit for bit: 1e-12
  // relative to each quantity's scale.
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(a)); };
  for (std::size_t k = 0; k < rd.samples.size(); ++k) {
    for (int i = 0; i < kStateSize; ++i) {
      EXPECT_PRED2(near, rd.samples[k].state(i), rj.samples[k].state(i).a) << k << " " << i;
    }
  }
  const OutputRow<double> od = CalcOutputRow(sd.model, rd.final_sample(), CalcLaunchPoint(sd.model, rd));
  const OutputRow<Jet> oj = CalcOutputRow(sj.model, rj.final_sample(), CalcLaunchPoint(sj.model, rj));
  for (int c = 0; c < kNumOutputColumns; ++c) {
    if (c == kColStep) continue;
    if (c == kColAeroRollRate) {
      // Eq 34 is a quotient of differences of nearly equal products (the brick falls with
      // little crossflow): round-off is amplified; 1e-9 relative.
      EXPECT_NEAR(od[c], oj[c].a, 1e-9 * (1.0 + std::abs(od[c])));
      continue;
    }
    if (c == kColRangeLongitudinal || c == kColRangeLatitudinal ||
        (c >= kColLaunchNorth && c <= kColGroundRange)) {
      // R_E times an angle formed from Earth-fixed coordinates that cancel to a few metres out
      // of 6.4e6 m, or differences of such coordinates (the launch-relative columns): the
      // absolute round-off is ~1e-9 m.
      EXPECT_NEAR(od[c], oj[c].a, 1e-8) << OutputColumnNames()[static_cast<std::size_t>(c)];
      continue;
    }
    EXPECT_PRED2(near, od[c], oj[c].a) << c;
  }
  // The step-size controller sees err^(-1/5) of an estimate formed with cancellation, so the
  // round-off differences above show in the step sizes at ~1e-8 relative; the accepted and
  // rejected sequences (checked above) are the same.
  EXPECT_NEAR(od[kColStep], oj[kColStep].a, 1e-6 * od[kColStep]);
}

/// A drag sphere launched east; parameters: drag coefficient and launch speed components.
template <typename T>
Scenario<T> Cannonball(const T& drag, const T& v_east, const T& v_up) {
  Scenario<T> s;
  s.model.earth = EarthModel::Wgs84(7.292115e-5);
  s.model.mass = {T(14.5939), Vec3<T>(T(4.88), T(4.88), T(4.88))};
  s.model.aero.constant.reference_area_m2 = T(0.0182415);
  s.model.aero.constant.drag_coefficient = drag;
  GeodeticInitialConditions<T> ic{{T(0), T(0), T(0)}, Vec3<T>(T(0), v_east, -v_up),
                                  T(units::kPi / 2), T(0), T(0), Vec3<T>::Zero(), true};
  s.initial_state = CalcGeodeticInitialState(s.model, ic, T(0));
  s.integrator.relative_tolerance = 1e-12;
  s.integrator.absolute_tolerance = 1e-12;
  s.termination.time_s = 60.0;
  s.termination.altitude_m = 0.0;  // impact: an event whose time depends on the parameters
  s.output.every_s = 1.0;
  return s;
}

TEST(DynamicsTest, AdDerivativesOfTheImpactPointMatchCentralDifferences) {
  const double cd = 0.1, ve = 304.8, vu = 304.8;
  const SimulationResult<Jet> rj = Simulate(Cannonball<Jet>(Jet(cd, 0), Jet(ve, 1), Jet(vu, 2)));
  ASSERT_TRUE(rj.ok());
  ASSERT_EQ(rj.reason, TerminationReason::kAltitude);
  const Scenario<Jet> sj = Cannonball<Jet>(Jet(cd, 0), Jet(ve, 1), Jet(vu, 2));
  const OutputRow<Jet> oj = CalcOutputRow(sj.model, rj.final_sample(), CalcLaunchPoint(sj.model, rj));

  const auto final_row = [](double c, double e, double u) {
    const Scenario<double> s = Cannonball<double>(c, e, u);
    const SimulationResult<double> r = Simulate(s);
    return CalcOutputRow(s.model, r.final_sample(), CalcLaunchPoint(s.model, r));
  };
  // Central differences with relative steps of 1e-5: truncation ~1e-10 relative, and the
  // integration error at 1e-12 tolerance perturbs each difference by ~1e-12/1e-5 = 1e-7 of the
  // quantity's scale. Accept 1e-5 relative.
  const double steps[3] = {cd * 1e-5, ve * 1e-5, vu * 1e-5};
  for (int k = 0; k < 3; ++k) {
    double plus[3] = {cd, ve, vu}, minus[3] = {cd, ve, vu};
    plus[k] += steps[k];
    minus[k] -= steps[k];
    const OutputRow<double> rp = final_row(plus[0], plus[1], plus[2]);
    const OutputRow<double> rm = final_row(minus[0], minus[1], minus[2]);
    // The launch-relative columns carry the derivatives too (launch point in T).
    for (int c : {kColTime, kColLongitude, kColVelocityEast, kColVelocityDown, kColLaunchEast,
                  kColLaunchUp, kColDownrange, kColGroundRange}) {
      const double fd = (rp[c] - rm[c]) / (2 * steps[k]);
      EXPECT_NEAR(oj[c].v[k], fd, 1e-5 * std::abs(fd) + 1e-9)
          << "column " << OutputColumnNames()[static_cast<std::size_t>(c)] << " parameter " << k;
    }
  }
}

TEST(DynamicsTest, RollingAndNonrollingAxesFlyTheSameBody) {
  // An axisymmetric spinning body with damping: the physical motion (position, velocity,
  // total angle of attack, spin) is independent of the choice of axes (report option a).
  const auto run = [](BodyAxes axes) {
    Scenario<double> s;
    s.model.earth = EarthModel::Wgs84(7.292115e-5);
    s.model.body_axes = axes;
    s.model.mass = {20.0, Vec3<double>(0.05, 1.2, 1.2)};
    ConstantAero<double>& a = s.model.aero.constant;
    a.reference_area_m2 = 0.008;
    a.reference_length_m = Vec3<double>(0.1, 0.1, 0.1);
    a.drag_coefficient = 0.3;
    a.normal_force_slope_per_rad = 8.0;
    a.pitching_moment_slope_per_rad = -12.0;
    a.damping_per_rad = Vec3<double>(-0.05, -150.0, -150.0);
    GeodeticInitialConditions<double> ic{{0.5, 0.2, 500.0}, Vec3<double>(250.0, 40.0, -120.0),
                                         0.3, 0.5, 0.0, Vec3<double>(60.0, 0.5, -0.3), false};
    s.initial_state = CalcGeodeticInitialState(s.model, ic, 0.0);
    s.integrator.relative_tolerance = 1e-11;
    s.integrator.absolute_tolerance = 1e-11;
    s.termination.time_s = 5.0;
    s.output.every_s = 0.25;
    const SimulationResult<double> r = Simulate(s);
    std::vector<OutputRow<double>> rows;
    for (const auto& sample : r.samples) rows.push_back(CalcOutputRow(s.model, sample));
    return std::make_pair(rows, r.stats.steps);
  };
  const auto [rolling, rolling_steps] = run(BodyAxes::kRolling);
  const auto [nonrolling, nonrolling_steps] = run(BodyAxes::kNonrolling);
  ASSERT_EQ(rolling.size(), nonrolling.size());
  // Both are integrated to 1e-11; differences are a few times that of the state scales.
  for (std::size_t k = 0; k < rolling.size(); ++k) {
    EXPECT_NEAR(rolling[k][kColAltitude], nonrolling[k][kColAltitude], 1e-5);
    EXPECT_NEAR(rolling[k][kColTotalAoa], nonrolling[k][kColTotalAoa], 1e-8);
    EXPECT_NEAR(rolling[k][kColP], nonrolling[k][kColP], 1e-8);
    EXPECT_NEAR(rolling[k][kColSpeedEarth], nonrolling[k][kColSpeedEarth], 1e-7);
    // Euler angles of the physical body agree too (roll through phi').
    EXPECT_NEAR(std::remainder(rolling[k][kColRoll] - nonrolling[k][kColRoll], 360.0), 0.0, 1e-6);
    EXPECT_NEAR(rolling[k][kColPitch], nonrolling[k][kColPitch], 1e-6);
  }
  // The report's point: the non-rolling frame needs fewer steps for a fast spinner.
  EXPECT_LT(nonrolling_steps, rolling_steps);
}

}  // namespace
}  // namespace sixdof
