// The robust design (issue #12): statistical terms over the dispersion samples of
// problems/optimize/finner_robust, their AD gradients against central differences, the samples'
// deviation rule, the same bits on 1 and 2 threads, and the file's checks.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "sixdof/core/error.h"
#include "sixdof/montecarlo/sample_design.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/optimize.h"
#include "sixdof/optimization/robust_validation.h"
#include "sixdof/problem/problem_schema.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof {
namespace {

/// The shipped robust problem flown for 0.3 s (the resonance passage) with 8 samples, and every
/// statistic as a term: the objective cvar + mean + mean_std, the constraints a quantile and a
/// chance constraint besides the nominal spin band.
OptimizationSpec SmallRobustSpec() {
  const std::string file = (testing::SourceDir() / "problems/optimize/finner_robust/optimize.toml").string();
  OptimizationSpec spec = LoadOptimization(file, {"termination.time_s=0.3"});
  spec.dispersion.samples = 8;
  ObjectiveTermSpec mean = spec.objective[0];
  mean.statistic = StatisticSpec{};
  mean.statistic.reduce = SampleReduce::kMean;
  ObjectiveTermSpec spread = mean;
  spread.statistic.reduce = SampleReduce::kMeanStd;
  spread.statistic.k = 1.5;
  spread.weight = 0.5;
  spec.objective.push_back(mean);
  spec.objective.push_back(spread);
  ConstraintSpec quantile;
  quantile.metric = spec.objective[0].metric;
  quantile.statistic.reduce = SampleReduce::kQuantile;
  quantile.statistic.level = 0.75;
  quantile.upper = 2.0;
  ConstraintSpec chance = quantile;
  chance.upper.reset();
  chance.statistic.reduce = SampleReduce::kChance;
  chance.statistic.above = 2.0;
  chance.statistic.probability = 0.25;
  spec.constraints.push_back(quantile);
  spec.constraints.push_back(chance);
  return spec;
}

TEST(RobustDesign, EveryStatisticsAdGradientMatchesCentralDifferences) {
  DesignProblem problem(SmallRobustSpec());
  // Three designs: below, inside and above the interior optimum's cant; launch spin inside and
  // at its bounds' neighbourhood.
  for (const std::vector<double>& x : {std::vector<double>{0.9, 20.0}, std::vector<double>{1.2, 60.0},
                                       std::vector<double>{1.6, 95.0}}) {
    const std::vector<GradientCheckRow> rows = problem.CheckGradient(x);
    ASSERT_EQ(rows.size(), 2u * (1 + 3)) << "objective + 3 constraints, 2 variables";
    for (const GradientCheckRow& r : rows) {
      // The steady spin does not depend on the launch spin: AD 0, differences ~1e-15.
      if (std::abs(r.ad) < 1e-10 && std::abs(r.fd) < 1e-10) continue;
      // Jet and double flights agree to round-off; the five-point differences' own spread
      // (r.uncertainty) is ~1e-9 relative here, so 1e-6 relative tests the derivative, not noise.
      EXPECT_LT(r.relative_error, 1e-6) << r.function << " / " << r.variable << " at x = [" << x[0] << ", "
                                        << x[1] << "]: AD " << r.ad << " FD " << r.fd;
    }
  }
}

TEST(RobustDesign, AMaxTermIsAnEpigraphVariableAndAMaxConstraintOneRowPerSample) {
  OptimizationSpec spec = SmallRobustSpec();
  spec.objective.resize(1);
  spec.objective[0].statistic = StatisticSpec{};
  spec.objective[0].statistic.reduce = SampleReduce::kMax;
  spec.constraints.resize(1);  // the nominal spin band
  ConstraintSpec worst;
  worst.metric = *ParseMetricName("peak_total_aoa_deg", nullptr);
  worst.statistic.reduce = SampleReduce::kMax;
  worst.upper = 1.5;
  spec.constraints.push_back(worst);
  DesignProblem problem(spec);
  ASSERT_EQ(problem.num_variables(), 3) << "cant, launch spin, t";
  ASSERT_EQ(problem.num_constraints(), 1 + 8 + 8) << "the band, 8 sample rows <= 1.5, 8 epigraph rows";
  // The rows' and t's derivatives by AD against differences at three designs.
  for (const std::vector<double>& x : {std::vector<double>{0.9, 20.0, 2.0}, std::vector<double>{1.2, 60.0, 1.0},
                                       std::vector<double>{1.6, 95.0, 0.5}}) {
    for (const GradientCheckRow& r : problem.CheckGradient(x)) {
      if (std::abs(r.ad) < 1e-10 && std::abs(r.fd) < 1e-10) continue;
      EXPECT_LT(r.relative_error, 1e-6) << r.function << " / " << r.variable << " at cant " << x[0];
    }
  }
  const OptimizationResult result = Optimize(problem, {});
  ASSERT_EQ(result.status, OptimizationStatus::kConverged) << result.message;
  // At the optimum t is the largest sample's peak (the epigraph is tight) and every row holds.
  const Evaluation& e = result.optimum;
  EXPECT_NEAR(result.x[2], e.metrics[0], 1e-5) << "t = max over the samples";
  EXPECT_LE(problem.MaxViolation(e), 10.0 * spec.solver.constraint_tolerance);
  EXPECT_NEAR(problem.UserObjective(e), result.x[2], 1e-12);
}

TEST(RobustDesign, ADispersedDesignVariableIsADeviationAddedToTheDesign) {
  const OptimizationSpec spec = SmallRobustSpec();
  DesignProblem problem(spec);
  const DispersedSamples& samples = *problem.samples();
  const SampleDesign& design = samples.design();
  for (std::size_t s = 0; s < 4; ++s) {
    const std::vector<double> inputs = design.Draw(samples.seed(), s);
    const std::vector<double> values = design.ProblemValues(inputs);
    double cant_draw = NAN;
    for (std::size_t j = 0; j < values.size(); ++j) {
      if (design.problem_paths()[j] == "aero.fin_cant_deg") cant_draw = values[j];
    }
    const ProblemSpec at = samples.SampleProblem(s, std::vector<double>{1.7, 40.0});
    // The base value is 1 deg: the sample's cant is 1.7 + (draw - 1).
    EXPECT_NEAR(at.aero.fin_cant_deg, 1.7 + (cant_draw - 1.0), 1e-14) << "sample " << s;
    EXPECT_NE(at.aero.asymmetry_b_deg, spec.base.aero.asymmetry_b_deg) << "the polar pair is written";
  }
}

TEST(RobustDesign, TheResultIsTheSameBitsOnOneAndTwoThreads) {
  const std::vector<double> x = {1.1, 50.0};
  Evaluation e[2];
  for (int threads : {1, 2}) {
    DesignProblem problem(SmallRobustSpec());
    const std::unique_ptr<Distributor> distributor = MakeLocalDistributor(threads);
    problem.set_distributor(distributor.get());
    e[threads - 1] = problem.Evaluate(x, true);
    ASSERT_TRUE(e[threads - 1].ok) << e[threads - 1].message;
  }
  EXPECT_EQ(e[0].objective, e[1].objective);
  EXPECT_EQ(e[0].objective_gradient, e[1].objective_gradient);
  EXPECT_EQ(e[0].constraints, e[1].constraints);
  EXPECT_EQ(e[0].constraint_gradients, e[1].constraint_gradients);
}

TEST(RobustDesign, TheNominalCounterpartHasNoStatistics) {
  const OptimizationSpec nominal = NominalCounterpart(SmallRobustSpec());
  EXPECT_FALSE(nominal.IsRobust());
  EXPECT_EQ(nominal.constraints.back().upper, 2.0) << "P(m > 2) <= p becomes m <= 2";
}

std::string Messages(const std::string& replace, const std::string& with) {
  const std::filesystem::path source = testing::SourceDir() / "problems/optimize/finner_robust";
  std::string text = testing::ReadFile(source / "optimize.toml");
  const std::size_t at = text.find(replace);
  EXPECT_NE(at, std::string::npos) << replace;
  if (at != std::string::npos) text.replace(at, replace.size(), with);
  try {
    ParseOptimization(text, (source / "optimize.toml").string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobustDesign, TheFileIsChecked) {
  EXPECT_NE(Messages("[dispersion]\nmontecarlo = \"montecarlo.toml\"", "[other]\nmontecarlo = \"montecarlo.toml\"")
                .find("objective[1].statistic = \"cvar\": expected \"nominal\", or a [dispersion] table"),
            std::string::npos);
  EXPECT_NE(Messages("validation_seed = 2", "validation_seed = 1")
                .find("dispersion.validation_seed = 1: expected a seed other than dispersion.seed = 1"),
            std::string::npos);
  EXPECT_NE(Messages("level = 0.95", "level = 0.95\nk = 3").find("objective[1].k = 3: expected no k"),
            std::string::npos);
  EXPECT_NE(Messages("lower = 150.0\nupper = 220.0", "statistic = \"chance\"\nupper = 220.0")
                .find("constraints[1].above (missing)"),
            std::string::npos);
  EXPECT_NE(Messages("path = \"aero.fin_cant_deg\"", "path = \"aero.asymmetry_a_deg\"")
                .find("variables[1].path = \"aero.asymmetry_a_deg\": expected a path that is not a coordinate"),
            std::string::npos);
}

}  // namespace
}  // namespace sixdof
