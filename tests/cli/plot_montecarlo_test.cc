// `sixdof plot` on a result folder of `sixdof montecarlo` as a user meets it, on the demo
// impact study (problems/montecarlo/demo_impact/montecarlo.toml, 40 samples): the figures as
// PNG and SVG with their scripts, the plots that `sixdof montecarlo` draws itself, no text of
// the folder in the scripts, bad input exiting 2, and no gnuplot not failing the study.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

const char* const kStudy = "problems/montecarlo/demo_impact/montecarlo.toml";

/// The figures of the demo: the impact dispersion and, for its five metrics (range, apogee,
/// flight time, impact north, impact east), histogram, running mean and influence.
std::vector<std::string> DemoFigures() {
  std::vector<std::string> names = {"impact_dispersion"};
  for (int k = 1; k <= 5; ++k) {
    for (const char* stem : {"histogram_", "running_mean_", "influence_"})
      names.push_back(stem + std::to_string(k));
  }
  return names;
}

void ExpectFigures(const fs::path& dir) {
  for (const std::string& name : DemoFigures()) {
    const std::string png = ReadFile(dir / (name + ".png"));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    const std::string svg = ReadFile(dir / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_TRUE(fs::exists(dir / (name + ".gp"))) << name;
  }
}

TEST(PlotMonteCarloCli, DrawsTheDispersionFiguresAsPngAndSvg) {
  SIXDOF_REQUIRE_GNUPLOT();
  const fs::path out = FreshTempDir("cli_plot_montecarlo") / "demo";
  const CommandResult run =
      RunSixdof(std::string("montecarlo ") + kStudy + " --samples 40 --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // sixdof montecarlo draws them into plots/ right after its result.
  ExpectFigures(out / "plots");

  // sixdof plot finds samples.csv and statistics.json and draws them again.
  const fs::path figures = out.parent_path() / "figures";
  const CommandResult plot = RunSixdof("plot " + out.string() + " --out " + figures.string());
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  ExpectFigures(figures);
  // Names come as gnuplot arguments, never as script text; the ellipses of both analyses.
  const std::string histogram = ReadFile(figures / "histogram_1.gp");
  EXPECT_EQ(histogram.find("range_m"), std::string::npos) << histogram;
  EXPECT_NE(histogram.find("xlabel ARG5"), std::string::npos) << histogram;
  const std::string impact = ReadFile(figures / "impact_dispersion.gp");
  EXPECT_NE(impact.find("\"1-sigma (39.3 %)\""), std::string::npos) << impact;
  EXPECT_NE(impact.find("\"linear 3-sigma (98.9 %)\""), std::string::npos) << impact;
  EXPECT_NE(impact.find("set size ratio -1"), std::string::npos) << impact;
  EXPECT_NE(impact.find("CEP"), std::string::npos) << impact;
}

TEST(PlotMonteCarloCli, BadSummaryExitsWithTwoAndNamesTheFile) {
  const fs::path dir = FreshTempDir("cli_plot_montecarlo_bad");
  std::ofstream(dir / "samples.csv") << "sample,x,status,y,steps,message\n0,1,ok,2,10,\n";
  std::ofstream(dir / "statistics.json") << "{}\n";
  std::ofstream(dir / "running_mean.csv") << "samples,y_mean,y_ci_low,y_ci_high\n1,2,NaN,NaN\n";
  const CommandResult missing = RunSixdof("plot " + dir.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find((dir / "summary.csv").string()), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("summary.csv written by sixdof montecarlo"), std::string::npos)
      << missing.output;

  std::ofstream(dir / "summary.csv")
      << "metric,column,n,mean,std,p1,p5,p50,p95,p99,above,below,influential_input,influential_column,"
         "rank_correlation\ny,7,1,2,NaN,2,2,2,2,2,,,x,2,NaN\n";
  const CommandResult column = RunSixdof("plot " + dir.string());
  EXPECT_EQ(column.exit_code, 2) << column.output;
  EXPECT_NE(column.output.find("summary.csv:2: column = 7"), std::string::npos) << column.output;
  EXPECT_FALSE(fs::exists(dir / "plots"));
}

TEST(PlotMonteCarloCli, WithoutGnuplotTheStudySaysSoAndSucceeds) {
  const fs::path out = FreshTempDir("cli_plot_montecarlo_nognuplot") / "demo";
  const CommandResult r = RunCommand("cd '" + SourceDir().string() + "' && PATH=/nonexistent '" +
                                     CliPath().string() + "' montecarlo " + kStudy +
                                     " --samples 8 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("montecarlo: gnuplot not found: no plots (apt-get install gnuplot-nox; then "
                          "sixdof plot DIR)"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(out / "samples.csv"));
  EXPECT_FALSE(fs::exists(out / "plots" / "impact_dispersion.png"));
}

}  // namespace
}  // namespace sixdof::testing
