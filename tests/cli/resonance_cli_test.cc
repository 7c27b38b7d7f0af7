// `sixdof run --resonance` ([analysis] resonance) and `sixdof plot` as a user meets them, on
// the Basic Finner problem (problems/basic_finner/problem.toml, ~0.3 s per run).

#include <gtest/gtest.h>

#include <fstream>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

const char* const kFinner = "problems/basic_finner/problem.toml";


TEST(ResonanceCli, RunWritesResonanceCsvAndTheSummaryCrossings) {
  const auto out = FreshTempDir("cli_resonance");
  const CommandResult r = RunSixdof(std::string("run ") + kFinner + " --resonance --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resonance: crossing at t = 2.57"), std::string::npos) << r.output;
  const CsvTable res = CsvTable::Read(out / "resonance.csv");
  const CsvTable traj = CsvTable::Read(out / "trajectory.csv");
  EXPECT_EQ(res.rows(), traj.rows());
  for (const char* column :
       {"time_s", "mach", "spin_radps", "gyroscopic_p_pcal", "static_m_pcal2", "damping_h_pcal",
        "magnus_t_pcal", "fast_frequency_radpcal", "slow_frequency_radpcal", "fast_damping_pcal",
        "slow_damping_pcal", "fast_frequency_radps", "slow_frequency_radps", "fast_damping_ps",
        "slow_damping_ps", "pitch_frequency_radps", "resonant_spin_radps", "spin_ratio",
        "gyroscopic_stability", "dynamic_stability", "effective_damping_ratio",
        "trim_amplification", "trim_phase_lag_deg", "trim_angle_deg", "steady_spin_radps",
        "aoa_fixed_plane_deg", "sideslip_fixed_plane_deg"}) {
    EXPECT_TRUE(res.Has(column)) << column;
  }
  // sigma = |p| / p_r row by row, and the total angle of attack is the trajectory's.
  for (std::size_t i = 0; i < res.rows(); i += 97) {
    EXPECT_NEAR(res.Column("spin_ratio")[i],
                std::abs(traj.Column("p_radps")[i]) / res.Column("resonant_spin_radps")[i], 1e-12);
    EXPECT_NEAR(res.Column("total_aoa_deg")[i], traj.Column("total_aoa_deg")[i], 1e-12);
  }
  const std::string summary = ReadFile(out / "summary.json");
  for (const char* key : {"\"resonance\": {", "\"crossings\": [", "\"kind\": \"crossing\"",
                          "\"direction\": \"down\"", "\"kappa\"", "\"dwell_time_s\"",
                          "\"passage_amplification\"", "\"steady_amplification\"",
                          "\"simulated\": {", "\"lock_in\": {", "\"crossing_count\": 2"}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  }
}

TEST(ResonanceCli, AnalysisKeyAndDeterminism) {
  const auto a = FreshTempDir("cli_resonance_key_a");
  const auto b = FreshTempDir("cli_resonance_key_b");
  const auto plain = FreshTempDir("cli_resonance_plain");
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --set analysis.resonance=true --out " + a.string())
                .exit_code, 0);
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + b.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(a / "resonance.csv"), ReadFile(b / "resonance.csv"));
  EXPECT_FALSE(ReadFile(a / "resonance.csv").empty());
  EXPECT_NE(ReadFile(a / "problem.resolved.toml").find("resonance = true"), std::string::npos);
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --quiet --out " + plain.string()).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(plain / "resonance.csv"));
  EXPECT_EQ(ReadFile(plain / "summary.json").find("\"resonance\""), std::string::npos);
}

TEST(PlotCli, DrawsTheThreePlotsAsPngAndSvg) {
  SIXDOF_REQUIRE_GNUPLOT();
  const auto out = FreshTempDir("cli_plot");
  ASSERT_EQ(RunSixdof(std::string("run ") + kFinner + " --resonance --quiet --out " + out.string()).exit_code, 0);
  const CommandResult r = RunSixdof("plot " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"total_aoa", "resonance", "rosette"}) {
    const std::string png = ReadFile(out / "plots" / (std::string(name) + ".png"));
    ASSERT_GT(png.size(), 1000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    const std::string svg = ReadFile(out / "plots" / (std::string(name) + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / (std::string(name) + ".gp"))) << name;
  }
  // Both crossings are marked (with their kappa) in the angle-of-attack plot.
  const std::string script = ReadFile(out / "plots" / "total_aoa.gp");
  EXPECT_NE(script.find("σ = 1 ↑\\nκ = 0.10"), std::string::npos) << script;
  EXPECT_NE(script.find("σ = 1 ↓\\nκ = 0.69"), std::string::npos) << script;
}

TEST(PlotCli, WithoutResonanceCsvDrawsWhatItCan) {
  SIXDOF_REQUIRE_GNUPLOT();
  const auto out = FreshTempDir("cli_plot_plain");
  ASSERT_EQ(RunSixdof("run problems/demo/finner_coast.toml --quiet --out " + out.string()).exit_code, 0);
  const auto figures = FreshTempDir("cli_plot_plain_figures");
  const CommandResult r = RunSixdof("plot " + out.string() + " --out " + figures.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no resonance.csv"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(figures / "total_aoa.png"));
  EXPECT_TRUE(std::filesystem::exists(figures / "rosette.svg"));
  EXPECT_FALSE(std::filesystem::exists(figures / "resonance.png"));
}

TEST(PlotCli, BadInputExitsWithTwoAndNamesThePath) {
  const auto empty = FreshTempDir("cli_plot_empty");
  const CommandResult no_trajectory = RunSixdof("plot " + empty.string());
  EXPECT_EQ(no_trajectory.exit_code, 2) << no_trajectory.output;
  EXPECT_NE(no_trajectory.output.find((empty / "trajectory.csv").string()), std::string::npos)
      << no_trajectory.output;
  EXPECT_NE(no_trajectory.output.find("written by sixdof run"), std::string::npos);

  const CommandResult no_folder = RunSixdof("plot " + (empty / "absent").string());
  EXPECT_EQ(no_folder.exit_code, 2) << no_folder.output;
  EXPECT_NE(no_folder.output.find((empty / "absent").string()), std::string::npos);

  std::ofstream(empty / "trajectory.csv") << "time_s,altitude_m\n0,1\n";
  const CommandResult columns = RunSixdof("plot " + empty.string());
  EXPECT_EQ(columns.exit_code, 2) << columns.output;
  EXPECT_NE(columns.output.find("total_aoa_deg (missing)"), std::string::npos) << columns.output;
}

TEST(PlotCli, MissingGnuplotSaysHowToInstallIt) {
  const auto out = FreshTempDir("cli_plot_nognuplot");
  ASSERT_EQ(RunSixdof("run problems/demo/finner_coast.toml --quiet --out " + out.string()).exit_code, 0);
  const CommandResult r = RunSixdof("plot " + out.string() + " --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("apt-get install gnuplot-nox"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "plots"));
}

}  // namespace
}  // namespace sixdof::testing
