// `sixdof optimize` as a user meets it: problem (a) converges and writes every file, the
// resonance amplification goes down, --check-gradient prints AD vs FD, bad files exit 2.

#include <gtest/gtest.h>

#include <fstream>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

const char* const kProblemA = "problems/optimize/finner_resonance/optimize.toml";

/// The number after "key": in a JSON text (first occurrence after `after`).
double JsonNumber(const std::string& json, const std::string& key, const std::string& after = "") {
  std::size_t at = after.empty() ? 0 : json.find("\"" + after + "\"");
  at = json.find("\"" + key + "\":", at);
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(json.substr(json.find(':', at) + 1));
}

TEST(OptimizeCliTest, ProblemAConvergesAndWritesEveryFile) {
  const auto out = FreshTempDir("optimize_a");
  const CommandResult r = RunSixdof(std::string("optimize ") + kProblemA + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("converged"), std::string::npos) << r.output;
  // Not a terminal: the first iterate's line, one every 5 s and the last (--verbose: every one).
  std::size_t lines = 0;
  for (std::size_t at = r.output.find("optimize: start "); at != std::string::npos;
       at = r.output.find("optimize: start ", at + 1))
    ++lines;
  EXPECT_GE(lines, 2u) << r.output;
  EXPECT_LE(lines, 2u + 10u) << r.output;
  for (const char* f : {"optimization.csv", "optimization.json", "optimum.toml", "trajectory.csv",
                        "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  if (testing::GnuplotAvailable()) {  // the figures, from gnuplot as every figure of sixdof
    EXPECT_NE(r.output.find("plots:"), std::string::npos);
    for (const char* f : {"total_aoa", "convergence", "trajectory", "speed", "spin"}) {
      EXPECT_TRUE(std::filesystem::exists(out / "plots" / (std::string(f) + ".png"))) << f;
      EXPECT_TRUE(std::filesystem::exists(out / "plots" / (std::string(f) + ".svg"))) << f;
    }
    // The legend gives both peaks; plot on the folder redraws the same figures.
    EXPECT_NE(ReadFile(out / "plots" / "total_aoa.gp").find("initial design (peak %.3g deg)"), std::string::npos);
    const std::string before = ReadFile(out / "plots" / "total_aoa.svg");
    ASSERT_EQ(RunSixdof("plot " + out.string() + " --quiet").exit_code, 0);
    EXPECT_EQ(ReadFile(out / "plots" / "total_aoa.svg"), before);
  }
  const std::string json = ReadFile(out / "optimization.json");
  EXPECT_NE(json.find("\"status\": \"converged\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"path\": \"aero.fin_cant_deg\""), std::string::npos);
  const double before = JsonNumber(json, "peak_amplification", "initial_flight");
  const double after = JsonNumber(json, "peak_amplification", "optimal_flight");
  EXPECT_LT(after, 0.7 * before) << "resonance amplification " << before << " -> " << after;
  // optimization.csv: one row per iteration with the variables' columns.
  const CsvTable csv = CsvTable::Read(out / "optimization.csv");
  EXPECT_GT(csv.rows(), 5u);
  EXPECT_LT(lines, csv.rows()) << "fewer progress lines than iterations without --verbose";
  EXPECT_TRUE(csv.Has("aero.fin_cant_deg") && csv.Has("gradient_norm") && csv.Has("simulations"));
  // optimum.toml is a problem file with the optimum written in: running it reproduces the
  // optimal trajectory.
  const std::string toml = ReadFile(out / "optimum.toml");
  EXPECT_NE(toml.find("fin_cant_deg = 1.29"), std::string::npos);
  const auto rerun = FreshTempDir("optimize_a_rerun");
  ASSERT_EQ(RunSixdof("run " + (out / "optimum.toml").string() + " --quiet --out " + rerun.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(rerun / "trajectory.csv"), ReadFile(out / "trajectory.csv"));
}

TEST(OptimizeCliTest, CheckGradientPrintsAdAndFiniteDifferences) {
  const CommandResult r = RunSixdof(std::string("optimize ") + kProblemA + " --check-gradient");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("aero.fin_cant_deg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("initial.p_radps"), std::string::npos);
  EXPECT_NE(r.output.find("largest relative difference"), std::string::npos);
}

TEST(OptimizeCliTest, BadFileExitsTwoWithLineKeyAndExpectation) {
  const auto dir = FreshTempDir("optimize_bad");
  std::ofstream(dir / "optimize.toml")
      << "[optimization]\nproblem = \"" << (SourceDir() / "problems/optimize/finner_resonance/problem.toml").string()
      << "\"\n[[variables]]\npath = \"aero.fin_cant_deg\"\nlower = 2.0\nupper = 1.0\n"
         "[[objective]]\nmetric = \"peak_total_aoa\"\n";
  const CommandResult r = RunSixdof("optimize " + (dir / "optimize.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("optimize.toml:6: variables[1].upper = 1.0: expected a number > lower = 2.0"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("objective[1].metric = \"peak_total_aoa\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const CommandResult alg = RunSixdof(std::string("optimize ") + kProblemA + " --algorithm LD_FOO");
  EXPECT_EQ(alg.exit_code, 2) << alg.output;
  EXPECT_NE(alg.output.find("--algorithm"), std::string::npos);
}

TEST(OptimizeCliTest, ARobustDesignWritesItsValidationAndItsResolvedCopyRunsAgain) {
  // problems/optimize/finner_robust shortened: 0.3 s of flight, 8 samples, 40 validation samples.
  const auto out = FreshTempDir("optimize_robust");
  const std::string flags = " --samples 8 --validation-samples 40 --threads 2 --set termination.time_s=0.3";
  const CommandResult r = RunSixdof("optimize problems/optimize/finner_robust/optimize.toml" + flags + " --out " +
                                    out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("objective term cvar95(peak_total_aoa_deg): "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("validation on 40 independent samples"), std::string::npos) << r.output;
  for (const char* f : {"validation.csv", "dispersion.resolved.toml", "optimization.resolved.toml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  if (testing::GnuplotAvailable()) {
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / "validation.png"));
    // Two designs, each an `every` range of 40 rows of validation.csv.
    const std::string script = ReadFile(out / "plots" / "validation.gp");
    EXPECT_NE(script.find("every ::0::39 "), std::string::npos) << script;
    EXPECT_NE(script.find("every ::40::79 "), std::string::npos) << script;
  }
  const std::string json = ReadFile(out / "optimization.json");
  EXPECT_NE(json.find("\"statistic\": \"cvar\""), std::string::npos);
  EXPECT_NE(json.find("\"validation\": {"), std::string::npos);
  EXPECT_NE(json.find("\"design\": \"nominal\""), std::string::npos);
  EXPECT_EQ(CsvTable::Read(out / "validation.csv").rows(), 80u) << "2 designs x 40 samples";
  // The resolved copy is self-contained (the dispersion beside it) and gives the same optimum.
  const auto again = FreshTempDir("optimize_robust_again");
  const CommandResult rerun =
      RunSixdof("optimize " + (out / "optimization.resolved.toml").string() + " --quiet --out " + again.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(ReadFile(again / "optimization.csv"), ReadFile(out / "optimization.csv"));
  EXPECT_EQ(ReadFile(again / "validation.csv"), ReadFile(out / "validation.csv"));
}

TEST(OptimizeCliTest, ABadDispersionExitsTwoNamingTheMonteCarloFile) {
  const auto dir = FreshTempDir("optimize_robust_bad");
  for (const char* f : {"optimize.toml", "problem.toml", "montecarlo.toml"}) {
    std::filesystem::copy_file(SourceDir() / "problems/optimize/finner_robust" / f, dir / f);
  }
  std::string mc = ReadFile(dir / "montecarlo.toml");
  mc.replace(mc.find("sigma = 5.0"), 11, "sigma = -5.0");
  std::ofstream(dir / "montecarlo.toml") << mc;
  const CommandResult r = RunSixdof("optimize " + (dir / "optimize.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("montecarlo.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dispersed[4].sigma = -5.0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  const CommandResult flag = RunSixdof(std::string("optimize ") + kProblemA + " --samples 8");
  EXPECT_EQ(flag.exit_code, 2) << flag.output;
  EXPECT_NE(flag.output.find("--samples = 8: expected an optimization file with a [dispersion] table"),
            std::string::npos) << flag.output;
}

}  // namespace
}  // namespace sixdof::testing
