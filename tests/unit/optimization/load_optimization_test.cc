// optimize.toml: a valid file with defaults, inline and file base problems, and bad files
// reported with file, line, key, value and expectation.

#include <gtest/gtest.h>

#include <algorithm>

#include "sixdof/core/error.h"
#include "sixdof/optimization/design_problem.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/optimization/optimize.h"
#include "support/reference.h"

namespace sixdof {
namespace {

const std::string kFile = "/tmp/dir/opt.toml";

std::string Base() {
  return "[base.vehicle]\nmass_kg = 14.59\ninertia_x_kgm2 = 4.88\ninertia_y_kgm2 = 4.88\n"
         "inertia_z_kgm2 = 4.88\n[base.aero]\nreference_area_m2 = 0.0182\ndrag_coefficient = 0.1\n"
         "[base.initial]\naltitude_m = 1000.0\nvelocity_east_mps = 100.0\n"
         "[base.termination]\ntime_s = 1.0\n";
}

std::string Good() {
  return "[optimization]\nname = \"t\"\n" + Base() +
         "[[variables]]\npath = \"initial.velocity_east_mps\"\nlower = 50.0\nupper = 150.0\n"
         "[[variables]]\npath = \"aero.drag_coefficient\"\nlower = 0.05\nupper = 0.2\nscale = 0.1\n"
         "[[objective]]\nmetric = \"range_m\"\n"
         "[[constraints]]\nmetric = \"peak_total_aoa_deg\"\nupper = 5.0\n";
}

/// The issues of a bad file.
std::vector<InputIssue> Issues(const std::string& text, const std::string& algorithm = "") {
  try {
    ParseOptimization(text, kFile, {}, algorithm);
  } catch (const InputError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

/// 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

bool Has(const std::vector<InputIssue>& issues, const std::string& key, int line, const std::string& expected) {
  for (const InputIssue& i : issues) {
    if (i.key_path == key && (line == 0 || i.line == line) && i.expected.find(expected) != std::string::npos &&
        i.file == kFile) {
      return true;
    }
  }
  std::string all;
  for (const InputIssue& i : issues) all += i.Format() + "\n";
  ADD_FAILURE() << "no issue " << key << " (line " << line << ", \"" << expected << "\") among:\n" << all;
  return false;
}

TEST(LoadOptimizationTest, DefaultsAndInlineBase) {
  const OptimizationSpec spec = ParseOptimization(Good(), kFile);
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.base.vehicle.mass_kg, 14.59);
  EXPECT_EQ(spec.base_source, kFile + " [base]");
  ASSERT_EQ(spec.variables.size(), 2u);
  EXPECT_EQ(spec.variables[0].initial, 100.0);  // the base problem's value
  EXPECT_EQ(spec.variables[0].scale, 100.0);    // upper - lower
  EXPECT_EQ(spec.variables[1].scale, 0.1);
  EXPECT_EQ(spec.solver.algorithm, "ipopt");
  EXPECT_EQ(spec.objective.front().metric.reduce, MetricReduce::kRange);
  // A gradient solver: maxima default to the softmax.
  EXPECT_EQ(spec.constraints.front().metric.smoothing, PeakSmoothing::kSoftmax);
  EXPECT_EQ(spec.constraints.front().Label(), "peak_total_aoa_deg <= 5");
  const OptimizationSpec direct = ParseOptimization(Good(), kFile, {}, "GN_DIRECT_L");
  EXPECT_EQ(direct.constraints.front().metric.smoothing, PeakSmoothing::kNone);
}

TEST(LoadOptimizationTest, BaseProblemFromAFileWithOverrides) {
  const std::string dir = (testing::SourceDir() / "problems/optimize/finner_resonance").string();
  const OptimizationSpec spec =
      LoadOptimization(dir + "/optimize.toml", {"termination.time_s=0.5"}, "LD_SLSQP");
  EXPECT_EQ(spec.base.termination.time_s, 0.5);
  EXPECT_EQ(spec.solver.algorithm, "LD_SLSQP");
  EXPECT_NE(spec.base_source.find("finner_resonance/problem.toml"), std::string::npos);
}

TEST(LoadOptimizationTest, BadFilesNameLineKeyAndExpectation) {
  std::string text = Good();
  text.replace(text.find("upper = 150.0"), 13, "upper = 40.0");
  EXPECT_TRUE(Has(Issues(text), "variables[1].upper", LineOf(text, "upper = 40.0"), "> lower = 50.0"));

  text = Good();
  text.replace(text.find("initial.velocity_east_mps\""), 26, "initial.velocity_est_mps\"");
  EXPECT_TRUE(Has(Issues(text), "variables[1].path", LineOf(text, "velocity_est"), "did you mean initial.velocity_east_mps"));

  text = Good();
  text.replace(text.find("\"range_m\""), 9, "\"range\"");
  EXPECT_TRUE(Has(Issues(text), "objective[1].metric", LineOf(text, "\"range\""), "range_m"));

  text = Good() + "[solver]\nalgoritm = \"ipopt\"\n";
  EXPECT_TRUE(Has(Issues(text), "solver.algoritm", LineOf(text, "algoritm"), "did you mean solver.algorithm"));

  text = Good() + "[solver]\nalgorithm = \"GN_DIRECT\"\n";
  EXPECT_TRUE(Has(Issues(text), "solver.algorithm", LineOf(text, "GN_DIRECT"), "GN_DIRECT_L"));

  text = Good();
  text.replace(text.find("upper = 5.0"), 11, "lower = 5.0\nequals = 1.0");
  EXPECT_TRUE(Has(Issues(text), "constraints[1].equals", 0, "not both"));

  text = Good();
  text.replace(text.find("lower = 50.0\n"), 13, "");
  EXPECT_TRUE(Has(Issues(text, "GN_DIRECT_L"), "variables[1]", LineOf(text, "[[variables]]"), "finite lower and upper bounds"));

  text = Good();
  text.replace(text.find("[[objective]]\nmetric = \"range_m\"\n"), 32, "");
  EXPECT_TRUE(Has(Issues(text), "objective", 0, "required"));

  // The base problem's own issues keep their lines in the optimization file, and name the
  // key as written there.
  text = Good();
  text.replace(text.find("mass_kg = 14.59"), 15, "mass_kg = -1.0");
  EXPECT_TRUE(Has(Issues(text), "base.vehicle.mass_kg", LineOf(text, "mass_kg = -1.0"), ""));
}

TEST(LoadOptimizationTest, SetUpChecksOfTheDesignProblem) {
  // A variable the problem does not use (the constant aero model has no fin cant).
  std::string text = Good();
  text.replace(text.find("aero.drag_coefficient\""), 22, "aero.fin_cant_deg\"\ninitial = 0.1");
  try {
    DesignProblem problem(ParseOptimization(text, kFile));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.issues(), "variables[2].path", LineOf(text, "aero.fin_cant_deg") - 1, "uses"));
  }
  // Amplification needs a trim angle.
  text = Good();
  text.replace(text.find("\"range_m\""), 9, "\"resonance_amplification\"");
  try {
    DesignProblem problem(ParseOptimization(text, kFile));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.issues(), "resonance_amplification", LineOf(text, "[[objective]]"), "configurational asymmetry"));
  }
  // An Ipopt option Ipopt does not know.
  text = Good() + "[solver.options]\nno_such_option = 3\n";
  DesignProblem problem(ParseOptimization(text, kFile));
  try {
    Optimize(problem);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Has(e.issues(), "solver.options.no_such_option", LineOf(text, "no_such_option"), "Ipopt option"));
  }
}

}  // namespace
}  // namespace sixdof
