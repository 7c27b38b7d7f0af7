// montecarlo.toml: a valid file with an inline base, its resolved copy, the FORMAT page, and
// bad files reported with file, line, key, value and expectation (unknown path, negative
// sigma, non-positive-definite covariance, reversed bounds, zero samples, a path dispersed
// twice, the [montecarlo] set entries).

#include <gtest/gtest.h>

#include <algorithm>

#include "sixdof/core/error.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/montecarlo/load_montecarlo.h"
#include "sixdof/montecarlo/montecarlo_schema.h"
#include "support/format_page_check.h"
#include "support/input_messages.h"

namespace sixdof {
namespace {

const std::string kFile = "/tmp/mcdir/montecarlo.toml";

std::string Base() {
  return "[base.vehicle]\nmass_kg = 14.59\ninertia_x_kgm2 = 4.88\ninertia_y_kgm2 = 4.88\n"
         "inertia_z_kgm2 = 4.88\n[base.aero]\nreference_area_m2 = 0.0182\ndrag_coefficient = 0.1\n"
         "asymmetry_a_deg = 0.3\nasymmetry_b_deg = 0.4\n"
         "[base.initial]\naltitude_m = 1000.0\nvelocity_east_mps = 100.0\n"
         "[base.termination]\ntime_s = 1.0\n";
}

std::string Good() {
  return "[montecarlo]\nsamples = 10\n"
         "[[dispersed]]\npath = \"aero.drag_coefficient\"\nsigma = 0.01\n"
         "[[dispersed]]\npath = \"initial.velocity_east_mps\"\ndistribution = \"uniform\"\n"
         "lower = 90.0\nupper = 110.0\n"
         "[[dispersed]]\npath = \"asym.orientation_deg\"\ndistribution = \"uniform\"\nlower = 0.0\n"
         "upper = 360.0\n"
         "[[polar]]\nname = \"asym\"\nx_path = \"aero.asymmetry_a_deg\"\ny_path = \"aero.asymmetry_b_deg\"\n"
         "[[correlated]]\npaths = [\"initial.velocity_north_mps\", \"initial.altitude_m\"]\n"
         "sigmas = [1.0, 2.0]\ncorrelation = [[1.0, 0.5], [0.5, 1.0]]\n"
         "[[metrics]]\nmetric = \"range_m\"\nabove = 100.0\n" +
         Base();
}

std::vector<InputIssue> Issues(const std::string& text) {
  return testing::IssuesOf([&] { ParseMonteCarlo(text, kFile); });
}

/// Whether an issue at `key` (and `line`, when not 0) expects something containing `expected`.
::testing::AssertionResult Has(const std::vector<InputIssue>& issues, const std::string& key,
                               const std::string& expected, int line = 0) {
  for (const InputIssue& i : issues) {
    if (i.key_path == key && (line == 0 || i.line == line) &&
        i.expected.find(expected) != std::string::npos && i.file == kFile) {
      return ::testing::AssertionSuccess();
    }
  }
  return ::testing::AssertionFailure() << "no issue " << key << " ~ " << expected << " in\n"
                                       << testing::FormatIssues(issues);
}

int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(LoadMonteCarlo, ValidFileHasNominalsAndDefaults) {
  const MonteCarloSpec spec = ParseMonteCarlo(Good(), kFile);
  EXPECT_EQ(spec.name, "mcdir");
  EXPECT_EQ(spec.samples, 10);
  EXPECT_EQ(spec.seed, 1u);
  ASSERT_EQ(spec.dispersed.size(), 3u);
  EXPECT_EQ(spec.dispersed[0].distribution, DistributionKind::kNormal);
  EXPECT_DOUBLE_EQ(spec.dispersed[0].nominal, 0.1);
  EXPECT_DOUBLE_EQ(spec.dispersed[1].nominal, 100.0);
  ASSERT_EQ(spec.polar.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.polar[0].nominal_magnitude, 0.5);                       // hypot(0.3, 0.4)
  EXPECT_NEAR(spec.polar[0].nominal_orientation_deg, 53.13010235415598, 1e-12);  // atan2(0.4, 0.3)
  EXPECT_DOUBLE_EQ(spec.dispersed[2].nominal, spec.polar[0].nominal_orientation_deg);
  ASSERT_EQ(spec.correlated.size(), 1u);
  EXPECT_EQ(spec.correlated[0].Covariance()[0][1], 1.0);  // 0.5 * 1 * 2
  ASSERT_EQ(spec.metrics.size(), 1u);
  EXPECT_EQ(spec.metrics[0].metric.smoothing, PeakSmoothing::kNone);
  EXPECT_EQ(*spec.metrics[0].above, 100.0);
}

TEST(LoadMonteCarlo, ResolvedCopyReadsBackTheSameStudy) {
  const MonteCarloSpec spec = ParseMonteCarlo(Good(), kFile);
  const std::string text = FormatResolvedMonteCarlo(spec);
  const MonteCarloSpec again = ParseMonteCarlo(text, kFile);
  EXPECT_TRUE(DifferingPaths(MonteCarloSchema(), &spec, &again).empty()) << text;
  EXPECT_EQ(again.dispersed[2].nominal, spec.dispersed[2].nominal);
}

TEST(LoadMonteCarlo, SetEntriesChangeTheBaseBeforeTheCommandLine) {
  const std::string text = testing::ReplaceFirst(
      Good(), "samples = 10\n",
      "samples = 10\nset = [\"wind.model=table\", \"wind.altitude_m=[0.0, 500.0]\", "
      "\"wind.north_mps_table=[0.0, 0.0]\", \"wind.east_mps_table=[1.0, 2.0]\"]\n"
      "[[dispersed]]\npath = \"wind.east_mps_table[1]\"\nsigma = 1.0\n");
  const MonteCarloSpec spec = ParseMonteCarlo(text, kFile, {"wind.east_mps_table=[1.0, 3.0]"});
  EXPECT_EQ(spec.base.wind.model, "table");
  EXPECT_DOUBLE_EQ(spec.dispersed[0].nominal, 3.0);  // the command line's, applied after
  const auto issues = Issues(testing::ReplaceFirst(text, "east_mps_table[1]", "east_mps_table[2]"));
  EXPECT_TRUE(Has(issues, "dispersed[1].path", "an element of wind.east_mps_table, which has 2"));
}

TEST(LoadMonteCarlo, UnknownPathNamesTheNearestOne) {
  const std::string text = testing::ReplaceFirst(Good(), "aero.drag_coefficient", "aero.drag_coeficient");
  EXPECT_TRUE(Has(Issues(text), "dispersed[1].path", "did you mean aero.drag_coefficient?",
                  LineOf(text, "aero.drag_coeficient")));
}

TEST(LoadMonteCarlo, NegativeSigmaIsRefused) {
  const std::string text = testing::ReplaceFirst(Good(), "sigma = 0.01", "sigma = -0.01");
  EXPECT_TRUE(Has(Issues(text), "dispersed[1].sigma", "> 0", LineOf(text, "sigma = -0.01")));
}

TEST(LoadMonteCarlo, NonPositiveDefiniteCorrelationIsRefused) {
  const std::string text =
      testing::ReplaceFirst(Good(), "[[1.0, 0.5], [0.5, 1.0]]", "[[1.0, 1.5], [1.5, 1.0]]");
  EXPECT_TRUE(Has(Issues(text), "correlated[1].correlation",
                  "correlation not positive definite (pivot 2"));
  const std::string covariance = testing::ReplaceFirst(
      testing::ReplaceFirst(Good(), "sigmas = [1.0, 2.0]\n", ""),
      "correlation = [[1.0, 0.5], [0.5, 1.0]]", "covariance = [[1.0, 3.0], [3.0, 4.0]]");
  EXPECT_TRUE(Has(Issues(covariance), "correlated[1].covariance", "not positive definite"));
  const std::string asymmetric =
      testing::ReplaceFirst(Good(), "[[1.0, 0.5], [0.5, 1.0]]", "[[1.0, 0.5], [0.4, 1.0]]");
  EXPECT_TRUE(Has(Issues(asymmetric), "correlated[1].correlation", "a symmetric matrix"));
  const std::string shape = testing::ReplaceFirst(Good(), "[[1.0, 0.5], [0.5, 1.0]]", "[[1.0, 0.5]]");
  EXPECT_TRUE(Has(Issues(shape), "correlated[1].correlation", "a 2 x 2 matrix"));
}

TEST(LoadMonteCarlo, ReversedBoundsAreRefused) {
  const std::string text = testing::ReplaceFirst(Good(), "lower = 90.0\nupper = 110.0",
                                                 "lower = 110.0\nupper = 90.0");
  EXPECT_TRUE(Has(Issues(text), "dispersed[2].upper", "a number > lower = 110",
                  LineOf(text, "upper = 90.0")));
}

TEST(LoadMonteCarlo, ZeroSamplesAreRefused) {
  const std::string text = testing::ReplaceFirst(Good(), "samples = 10", "samples = 0");
  EXPECT_TRUE(Has(Issues(text), "montecarlo.samples", ">= 1", LineOf(text, "samples = 0")));
}

TEST(LoadMonteCarlo, APathDispersedTwiceIsRefused) {
  const std::string twice = testing::ReplaceFirst(
      Good(), "[[metrics]]", "[[dispersed]]\npath = \"initial.altitude_m\"\nsigma = 1.0\n[[metrics]]");
  EXPECT_TRUE(Has(Issues(twice), "correlated[1].paths", "not already dispersed (by dispersed[4])"));
  // A polar pair's coordinate is written by the pair.
  const std::string polar = testing::ReplaceFirst(
      Good(), "[[metrics]]", "[[dispersed]]\npath = \"aero.asymmetry_a_deg\"\nsigma = 0.1\n[[metrics]]");
  EXPECT_TRUE(Has(Issues(polar), "polar[1].x_path", "not already dispersed (by dispersed[4])"));
}

TEST(LoadMonteCarlo, ParametersADistributionDoesNotTakeAreRefused) {
  const std::string text = testing::ReplaceFirst(Good(), "upper = 110.0\n", "upper = 110.0\nsigma = 2.0\n");
  EXPECT_TRUE(Has(Issues(text), "dispersed[2].sigma", "no sigma for a uniform distribution"));
  const std::string missing = testing::ReplaceFirst(Good(), "sigma = 0.01\n", "");
  EXPECT_TRUE(Has(Issues(missing), "dispersed[1].sigma", "required for a normal distribution"));
  const std::string choice = testing::ReplaceFirst(
      Good(), "sigma = 0.01\n", "distribution = \"choice\"\nvalues = [0.1, 0.2]\nweights = [1.0]\n");
  EXPECT_TRUE(Has(Issues(choice), "dispersed[1].weights", "one weight per value (2)"));
  const std::string far = testing::ReplaceFirst(
      Good(), "sigma = 0.01\n", "distribution = \"truncated_normal\"\nsigma = 0.001\nlower = 1.0\nupper = 2.0\n");
  EXPECT_TRUE(Has(Issues(far), "dispersed[1].lower", "37"));
}

TEST(LoadMonteCarlo, MissingInputsAndMetricsAreNamed) {
  const std::string none = "[montecarlo]\n[[metrics]]\nmetric = \"range_m\"\n" + Base();
  EXPECT_TRUE(Has(Issues(none), "dispersed", "at least one [[dispersed]] or [[correlated]]"));
  const std::string metric = testing::ReplaceFirst(Good(), "metric = \"range_m\"", "metric = \"rnage_m\"");
  EXPECT_TRUE(Has(Issues(metric), "metrics[1].metric", "range_m"));
}

TEST(FormatPage, MonteCarloFile) {
  EXPECT_TRUE(testing::FormatPageMatches("problems/montecarlo/FORMAT.md", MonteCarloSchema()));
}

}  // namespace
}  // namespace sixdof
