// The Monte Carlo study against closed forms: drag-free flight over a flat-enough range with
// normal launch-speed and elevation errors, R = v^2 sin(2 gamma) / g. The sample mean and
// variance agree with the exact moments of R within their sampling errors, and the linear
// covariance J Sigma J^T agrees with the first-order covariance from central differences of
// the simulation to 1e-6 relative. Also: the sample design's streams and polar pairs, and the
// same records on 1 and 3 threads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sixdof/montecarlo/linear_covariance.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/montecarlo/montecarlo_study.h"
#include "sixdof/montecarlo/statistics.h"

namespace sixdof {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
constexpr double kSpeed = 30.0, kSpeedSigma = 0.3;            // m/s
constexpr double kGammaDeg = 30.0, kGammaSigmaDeg = 0.5;      // deg

/// A vacuum (zero density, zero coefficients), a non-rotating sphere with g = 9.80665 at the
/// surface: the flight is a parabola to the flat-Earth closed form within the sphere's
/// curvature and the inverse-square fall of g over ~20 m of height (~1e-5 relative).
std::string Study(long samples, const std::string& extra = "") {
  return "[montecarlo]\nsamples = " + std::to_string(samples) + "\nseed = 11\n" + extra +
         "[[dispersed]]\npath = \"initial.speed_earth_mps\"\nsigma = " + std::to_string(kSpeedSigma) +
         "\n[[dispersed]]\npath = \"initial.flight_path_angle_deg\"\nsigma = " +
         std::to_string(kGammaSigmaDeg) +
         "\n[[metrics]]\nmetric = \"range_m\"\n"
         "[base.earth]\nmodel = \"sphere\"\ngravity = \"inverse_square\"\nrotation = false\n"
         "surface_gravity_mps2 = 9.80665\n"
         "[base.atmosphere]\nmodel = \"constant\"\ndensity_kgpm3 = 0.0\n"
         "[base.vehicle]\nmass_kg = 1.0\ninertia_x_kgm2 = 0.01\ninertia_y_kgm2 = 0.1\n"
         "inertia_z_kgm2 = 0.1\n[base.aero]\nmodel = \"constant\"\nreference_area_m2 = 0.01\n"
         "[base.initial]\ntype = \"report\"\naltitude_m = 0.0\nspeed_earth_mps = " +
         std::to_string(kSpeed) + "\nflight_path_angle_deg = " + std::to_string(kGammaDeg) +
         "\nazimuth_deg = 30.0\n"
         "[base.integrator]\nrelative_tolerance = 1e-12\nabsolute_tolerance = 1e-12\n"
         "[base.output]\nevery_s = 0.05\n[base.termination]\ntime_s = 100.0\naltitude_m = 0.0\n";
}

MonteCarloStudy Make(long samples, const std::string& extra = "") {
  return MonteCarloStudy(ParseMonteCarlo(Study(samples, extra), "/tmp/mc/montecarlo.toml"));
}

double Range(double v, double gamma) { return v * v * std::sin(2.0 * gamma) / kG; }

TEST(MonteCarloStudy, NominalFlightIsTheClosedFormParabola) {
  const MonteCarloStudy study = Make(1);
  const PointResult nominal = study.evaluator().Evaluate(
      study.design().ProblemValues(study.design().Means()), false);
  ASSERT_TRUE(nominal.ok()) << nominal.message;
  // Sphere curvature and g(h): ~1e-5 relative over 80 m of range and 11 m of height.
  const double departure = nominal.metrics[0] / Range(kSpeed, kGammaDeg * kPi / 180) - 1.0;
  std::printf("simulated range / closed form - 1 = %.3e\n", departure);
  EXPECT_NEAR(departure, 0.0, 5e-5);
}

TEST(MonteCarloStudy, SampleMomentsAgreeWithTheExactMomentsWithinTheirErrors) {
  const MonteCarloStudy study = Make(4000);
  std::vector<std::uint64_t> indices(4000);
  for (std::uint64_t i = 0; i < indices.size(); ++i) indices[i] = i;
  const auto distributor = MakeLocalDistributor(2);
  const std::vector<SampleRecord> records = RunSamples(study, indices, *distributor, {});
  std::vector<double> range;
  for (const SampleRecord& r : records) {
    ASSERT_TRUE(r.ok()) << r.message;
    range.push_back(r.metrics[0]);
  }
  // Exact moments of R = v^2 sin(2 gamma) / g, v ~ N(mu, s^2), gamma ~ N(m, t^2) independent:
  // E[v^2] = mu^2 + s^2, E[v^4] = mu^4 + 6 mu^2 s^2 + 3 s^4, E[sin 2g] = sin(2m) e^{-2t^2},
  // E[sin^2 2g] = (1 - cos(4m) e^{-8t^2}) / 2.
  const double mu = kSpeed, s = kSpeedSigma, m = kGammaDeg * kPi / 180, t = kGammaSigmaDeg * kPi / 180;
  const double ev2 = mu * mu + s * s, ev4 = std::pow(mu, 4) + 6 * mu * mu * s * s + 3 * std::pow(s, 4);
  const double es = std::sin(2 * m) * std::exp(-2 * t * t);
  const double es2 = 0.5 * (1.0 - std::cos(4 * m) * std::exp(-8 * t * t));
  const double mean = ev2 * es / kG, variance = ev4 * es2 / (kG * kG) - mean * mean;
  const SampleSummary summary = Summarize(range);
  const double n = static_cast<double>(range.size());
  // Four standard errors (a fixed seed: deterministic; 4 SE is exceeded with p = 6e-5) plus
  // the model's 5e-5 relative departure from the flat-Earth parabola.
  EXPECT_NEAR(summary.mean, mean, 4.0 * std::sqrt(variance / n) + 5e-5 * mean);
  EXPECT_TRUE(summary.mean_lower <= mean + 5e-5 * mean && mean - 5e-5 * mean <= summary.mean_upper)
      << "the exact mean inside the sample mean's 95 % interval";
  // Var of the sample variance ~ 2 sigma^4 / (n - 1) for a near-normal R (its excess
  // kurtosis is ~0 here: R is nearly linear in the inputs).
  const double sample_variance = summary.std_dev * summary.std_dev;
  std::printf("mean %.9g (exact %.9g, %.2f SE); variance %.6g (exact %.6g, %.2f SE)\n", summary.mean,
              mean, (summary.mean - mean) / std::sqrt(variance / n), sample_variance, variance,
              (sample_variance - variance) / (variance * std::sqrt(2.0 / (n - 1))));
  EXPECT_NEAR(sample_variance, variance, 4.0 * variance * std::sqrt(2.0 / (n - 1)) + 1e-4 * variance);
}

TEST(MonteCarloStudy, LinearCovarianceIsTheFirstOrderCovarianceOfTheSimulation) {
  const MonteCarloStudy study = Make(1);
  const LinearCovariance linear = RunLinearCovariance(study);
  ASSERT_TRUE(linear.ok()) << linear.message;
  EXPECT_EQ(linear.path_method, (std::vector<std::string>{"ad", "ad"}));
  // Central differences of the double simulation, Richardson-extrapolated (error O(h^4)):
  // at h = 1e-2 of each sigma the truncation is ~1e-10 relative and the integration noise
  // (tolerance 1e-12) / h ~ 1e-9: well inside 1e-6.
  const std::vector<double> x0 = study.design().Means();
  const std::vector<double> sigma = {kSpeedSigma, kGammaSigmaDeg};
  // Every metric: range_m and the dispersion point's impact_north_m, impact_east_m (the
  // launch azimuth is 30 deg, so both components move with both inputs).
  ASSERT_EQ(study.metrics().size(), 3u);
  std::vector<std::vector<double>> j(3, std::vector<double>(2));
  for (std::size_t i = 0; i < 2; ++i) {
    const auto at = [&](double dx) {
      std::vector<double> x = x0;
      x[i] += dx;
      return study.evaluator().Evaluate(study.design().ProblemValues(x), false).metrics;
    };
    const double h = 1e-2 * sigma[i];
    const auto p1 = at(h), m1 = at(-h), p2 = at(2 * h), m2 = at(-2 * h);
    for (std::size_t k = 0; k < 3; ++k) {
      const double d1 = (p1[k] - m1[k]) / (2 * h), d2 = (p2[k] - m2[k]) / (4 * h);
      j[k][i] = (4 * d1 - d2) / 3;
      std::printf("d %s / d input %zu: AD %.15g, FD %.15g (%.1e)\n", study.metrics()[k].name.c_str(),
                  i, linear.jacobian[k][i], j[k][i], linear.jacobian[k][i] / j[k][i] - 1.0);
      EXPECT_NEAR(linear.jacobian[k][i] / j[k][i] - 1.0, 0.0, 1e-6) << k << " " << i;
    }
  }
  // The Jet flight's values are the double flight's, to round-off (Jet arithmetic rounds
  // differently: README "Design", Derivatives).
  const std::vector<double> p0 = study.design().ProblemValues(x0);
  const PointResult nominal = study.evaluator().Evaluate(p0, false);
  const PointResult jet = study.evaluator().Evaluate(p0, true);
  ASSERT_TRUE(jet.ok()) << jet.message;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(jet.metrics[k], nominal.metrics[k], 1e-9 * std::abs(nominal.metrics[k])) << k;
  }
  const auto& jr = j[0];
  const double first_order = jr[0] * jr[0] * sigma[0] * sigma[0] + jr[1] * jr[1] * sigma[1] * sigma[1];
  EXPECT_NEAR(linear.covariance[0][0] / first_order - 1.0, 0.0, 1e-6);
  // And the closed form's: dR/dv = 2 v sin(2g) / g, dR/dg = 2 v^2 cos(2g) / g (per rad),
  // to the model's 1e-4.
  const double g = kGammaDeg * kPi / 180;
  EXPECT_NEAR(linear.jacobian[0][0] / (2 * kSpeed * std::sin(2 * g) / kG) - 1.0, 0.0, 1e-4);
  EXPECT_NEAR(linear.jacobian[0][1] / (2 * kSpeed * kSpeed * std::cos(2 * g) / kG * kPi / 180) - 1.0,
              0.0, 1e-4);
  EXPECT_EQ(linear.jet_simulations, 1);
}

TEST(MonteCarloStudy, AnInputDrawsFromItsOwnStreamAndPolarPairsWriteTheirCoordinates) {
  const MonteCarloStudy a = Make(10);
  const MonteCarloStudy b = Make(10, "");
  const std::string more =
      "[[dispersed]]\npath = \"ab.orientation_deg\"\ndistribution = \"uniform\"\nlower = 0.0\n"
      "upper = 360.0\n[[polar]]\nname = \"ab\"\nx_path = \"initial.q_radps\"\ny_path = \"initial.r_radps\"\n";
  const MonteCarloStudy c(ParseMonteCarlo(Study(10) + more, "/tmp/mc/montecarlo.toml"));
  for (std::uint64_t i = 0; i < 10; ++i) {
    EXPECT_EQ(a.Inputs(i), b.Inputs(i));
    const std::vector<double> x = c.Inputs(i);
    ASSERT_EQ(x.size(), 3u);
    EXPECT_EQ(x[0], a.Inputs(i)[0]) << "adding an input leaves the others' draws alone";
    EXPECT_EQ(x[1], a.Inputs(i)[1]);
  }
  // The pair (q, r) has the base magnitude 0 here: give it one through --set.
  const MonteCarloStudy d(ParseMonteCarlo(Study(10) + more, "/tmp/mc/montecarlo.toml",
                                          {"initial.q_radps=3.0", "initial.r_radps=4.0"}));
  EXPECT_EQ(d.design().problem_paths(),
            (std::vector<std::string>{"initial.speed_earth_mps", "initial.flight_path_angle_deg",
                                      "initial.q_radps", "initial.r_radps"}));
  const std::vector<double> x = {30.0, 30.0, 90.0};
  const std::vector<double> p = d.design().ProblemValues(x);
  EXPECT_NEAR(p[2], 0.0, 1e-14);  // 5 cos(90 deg)
  EXPECT_NEAR(p[3], 5.0, 1e-14);
  const auto jacobian = d.design().ProblemJacobian(x);
  EXPECT_NEAR(jacobian[2][2], -5.0 * kPi / 180, 1e-15);  // d(r cos phi)/d(phi deg)
  EXPECT_NEAR(jacobian[3][2], 0.0, 1e-15);
}

TEST(MonteCarloStudy, RecordsDoNotDependOnTheThreadCount) {
  const MonteCarloStudy study = Make(30);
  std::vector<std::uint64_t> indices = {0, 3, 4, 9, 10, 11, 29};
  const auto one = MakeLocalDistributor(1), three = MakeLocalDistributor(3);
  SampleRunOptions options;
  options.block = 2;
  const auto a = RunSamples(study, indices, *one, options);
  const auto b = RunSamples(study, indices, *three, options);
  ASSERT_EQ(a.size(), indices.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, indices[k]);
    EXPECT_EQ(EncodeRecord(a[k]), EncodeRecord(b[k]));
  }
}

}  // namespace
}  // namespace sixdof
