// `sixdof montecarlo` as a user meets it: every file written, the same bytes on 1 and 2
// threads, --only reproduces rows of the full run, --resume after a kill gives the files of an
// uninterrupted run, and bad input exits 2 with nothing written. (The MPI run is
// tests/mpi/montecarlo_mpi_check.sh, label mpi.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

// The Basic Finner study shortened to 0.6 s of flight (resonance at launch): ~5 ms a sample.
const std::string kStudy =
    "montecarlo problems/montecarlo/basic_finner_dispersion/montecarlo.toml --no-plots --quiet "
    "--set termination.time_s=0.6 --samples 40 ";

const std::vector<std::string> kFiles = {"samples.csv",     "statistics.json", "summary.csv",
                                         "running_mean.csv", "ellipses.csv",    "point.csv",
                                         "montecarlo.resolved.toml"};

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(MonteCarloCliTest, WritesEveryFileWithTheSameBytesOnOneAndTwoThreads) {
  const fs::path one = FreshTempDir("mc_threads1"), two = FreshTempDir("mc_threads2");
  const CommandResult a = RunSixdof(kStudy + "--threads 1 --out " + one.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const CommandResult b = RunSixdof(kStudy + "--threads 2 --block 3 --out " + two.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const std::string& f : kFiles) {
    ASSERT_TRUE(fs::exists(one / f)) << f;
    // The resolved copies differ in block = 3 alone, statistics.json in its command line alone.
    if (f != "montecarlo.resolved.toml") {
      EXPECT_TRUE(WithoutRunLines(ReadFile(one / f)) == WithoutRunLines(ReadFile(two / f))) << f;
    }
  }
  EXPECT_FALSE(fs::exists(one / ".sixdof-journal")) << "a complete run removes its journal";
  const std::vector<std::string> rows = Lines(ReadFile(one / "samples.csv"));
  ASSERT_EQ(rows.size(), 41u);
  EXPECT_EQ(rows[0].rfind("sample,asymmetry.magnitude,asymmetry.orientation_deg,aero.fin_cant_deg,", 0), 0u)
      << rows[0];
  const std::string json = ReadFile(one / "statistics.json");
  for (const char* key : {"\"percentiles\"", "\"exceedance\"", "\"clopper_pearson\"",
                          "\"rank_correlation\"", "\"cep_m\"", "\"ellipses\"", "\"ok\": 40"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

TEST(MonteCarloCliTest, OnlyReproducesRowsOfTheFullRun) {
  const fs::path full = FreshTempDir("mc_full"), only = FreshTempDir("mc_only");
  ASSERT_EQ(RunSixdof(kStudy + "--out " + full.string()).exit_code, 0);
  const CommandResult r = RunSixdof(kStudy + "--only 37,5,17 --out " + only.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> all = Lines(ReadFile(full / "samples.csv"));
  const std::vector<std::string> some = Lines(ReadFile(only / "samples.csv"));
  ASSERT_EQ(some.size(), 4u);
  EXPECT_EQ(some[0], all[0]);
  EXPECT_EQ(some[1], all[1 + 5]);
  EXPECT_EQ(some[2], all[1 + 17]);
  EXPECT_EQ(some[3], all[1 + 37]);
  EXPECT_NE(ReadFile(only / "statistics.json").find("\"only\": true"), std::string::npos);
  const CommandResult bad = RunSixdof(kStudy + "--only 3,40 --out " + FreshTempDir("mc_only_bad").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--only = 3,40: expected comma-separated sample indices from 0 to 39"),
            std::string::npos) << bad.output;
}

TEST(MonteCarloCliTest, ResumeAfterAKillGivesTheFilesOfAnUninterruptedRun) {
  const fs::path full = FreshTempDir("mc_resume_full"), cut = FreshTempDir("mc_resume_cut");
  const std::string study = kStudy + "--threads 2 --block 2 ";
  ASSERT_EQ(RunSixdof(study + "--out " + full.string()).exit_code, 0);
  // Killed (SIGKILL: no chance to clean up) once its journal holds 13 samples.
  const fs::path journal = cut / ".sixdof-journal";
  const CommandResult killed = RunSixdof(
      study + "--out " + cut.string() + " & pid=$!; while [ \"$(wc -l < " + journal.string() +
      " 2>/dev/null || echo 0)\" -lt 14 ]; do sleep 0.01; done; kill -9 $pid; wait $pid; exit 0");
  ASSERT_TRUE(fs::exists(journal)) << killed.output;
  ASSERT_FALSE(fs::exists(cut / "samples.csv")) << "killed before the end";
  const CommandResult resumed = RunSixdof(study + "--resume --out " + cut.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const std::string& f : kFiles) {  // but for the command line (--resume, --out)
    EXPECT_TRUE(WithoutRunLines(ReadFile(cut / f)) == WithoutRunLines(ReadFile(full / f))) << f;
  }
  EXPECT_FALSE(fs::exists(journal));
  // Another study's journal is not resumed.
  ASSERT_EQ(RunSixdof(study + "--out " + cut.string() + " & pid=$!; while [ ! -s " +
                      journal.string() + " ]; do sleep 0.01; done; kill -9 $pid; wait $pid; exit 0")
                .exit_code,
            0);
  const CommandResult other = RunSixdof(study + "--seed 7 --resume --out " + cut.string());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("written by another study"), std::string::npos) << other.output;
}

/// The number after "key": at or after `from` in a JSON text.
double JsonNumber(const std::string& json, const std::string& key, std::size_t from) {
  const std::size_t at = json.find("\"" + key + "\":", from);
  EXPECT_NE(at, std::string::npos) << key;
  return at == std::string::npos ? NAN : std::stod(json.substr(json.find(':', at) + 1));
}

TEST(MonteCarloCliTest, DemoImpactMonteCarloAndLinearCovarianceAgree) {
  // Problem (b) with 400 samples (output every 0.5 s: the impact point is the terminal
  // event's, exact whatever the output grid). A sample standard deviation of n normal draws
  // has a relative standard error of 1 / sqrt(2 (n - 1)) = 3.5 %: the linear sigma must be
  // within 3 of them (10.6 %), on every metric.
  const fs::path out = FreshTempDir("mc_demo_linear");
  const CommandResult r = RunSixdof(
      "montecarlo problems/montecarlo/demo_impact/montecarlo.toml --samples 400 --no-plots "
      "--quiet --set output.every_s=0.5 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string json = ReadFile(out / "statistics.json");
  for (const char* metric : {"range_m", "flight_time_s", "impact_north_m", "impact_east_m"}) {
    const std::size_t at = json.find(std::string("\"name\": \"") + metric + "\"");
    ASSERT_NE(at, std::string::npos) << metric;
    const double mc = JsonNumber(json, "std", at);
    const double linear = JsonNumber(json, "std", json.find("\"linear\":", at));
    std::printf("%s: sigma Monte Carlo %.6g, linear %.6g (%.1f %%)\n", metric, mc, linear,
                100.0 * (mc / linear - 1.0));
    EXPECT_NEAR(mc / linear, 1.0, 3.0 / std::sqrt(2.0 * 399.0)) << metric;
  }
  EXPECT_NE(json.find("\"wind.east_mps\": \"central_difference\""), std::string::npos);
  EXPECT_NE(json.find("\"initial.azimuth_deg\": \"ad\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "linear.csv"));
}

TEST(MonteCarloCliTest, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = FreshTempDir("mc_bad");
  const fs::path file = dir / "montecarlo.toml";
  std::ofstream(file) << "[montecarlo]\nsamples = 0\n"
                         "[[dispersed]]\npath = \"aero.fin_cnt_deg\"\nsigma = -1.0\n"
                         "[[correlated]]\npaths = [\"initial.p_radps\", \"initial.q_radps\"]\n"
                         "covariance = [[1.0, 2.0], [2.0, 1.0]]\n"
                         "[[dispersed]]\npath = \"initial.r_radps\"\ndistribution = \"uniform\"\n"
                         "lower = 2.0\nupper = 1.0\n"
                         "[[metrics]]\nmetric = \"peak_total_aoa_deg\"\n"
                         "[base.vehicle]\nmass_kg = 1.0\ninertia_x_kgm2 = 1.0\ninertia_y_kgm2 = 1.0\n"
                         "inertia_z_kgm2 = 1.0\n[base.aero]\nreference_area_m2 = 0.01\n"
                         "[base.initial]\nvelocity_east_mps = 100.0\n[base.termination]\ntime_s = 1.0\n";
  const fs::path out = dir / "out";
  const CommandResult r = RunSixdof("montecarlo " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* expected :
       {":2: montecarlo.samples = 0: expected an integer >= 1",
        ":4: dispersed[1].path = \"aero.fin_cnt_deg\": expected a numeric scalar path of the problem",
        "did you mean aero.fin_cant_deg?", ":5: dispersed[1].sigma = -1.0: expected",
        "correlated[1].covariance", "covariance not positive definite (pivot 2 = -3)",
        ":13: dispersed[2].upper = 1.0: expected a number > lower = 2"}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "nothing written";
  const CommandResult flag = RunSixdof(kStudy + "--samples 0 --out " + out.string());
  EXPECT_EQ(flag.exit_code, 2) << flag.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sixdof::testing
