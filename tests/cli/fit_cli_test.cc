// `sixdof fit` and `sixdof measure` as a user meets them: the shipped problems converge to the
// truth within 3 sigma and write their files, the measurement files are reproduced by the
// documented `sixdof measure` commands byte for byte, bad input exits 2 with nothing written,
// a rank-deficient fit exits 3 with the reason in fit.json.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>

#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

struct Estimate {
  double estimate = NAN;
  double std_error = NAN;
};

/// estimate and std_error of the fit.json parameter entry named `name`.
Estimate FindEstimate(const std::string& json, const std::string& name) {
  const std::regex entry("\"name\": \"" + std::regex_replace(name, std::regex(R"([.\[\]@=])"), R"(\$&)") +
                         "\"[^}]*\"estimate\": ([^,\\n]+),[^}]*\"std_error\": ([^,\\n]+),");
  std::smatch m;
  if (!std::regex_search(json, m, entry)) return {};
  return {std::stod(m[1]), m[2] == "null" ? NAN : std::stod(m[2])};
}

/// Checks every parameter of a fit.json against the true values of the flights' problems.
void ExpectWithinThreeSigma(const std::string& json, const std::string& path, double truth,
                            const std::string& flight = "") {
  const std::string name = flight.empty() ? path : path + "@" + flight;
  const Estimate e = FindEstimate(json, name);
  ASSERT_FALSE(std::isnan(e.estimate)) << name << " not in fit.json";
  ASSERT_FALSE(std::isnan(e.std_error)) << name;
  const double z = (e.estimate - truth) / e.std_error;
  std::cout << "  " << name << ": " << e.estimate << " +- " << e.std_error << " (truth " << truth
            << ", " << z << " sigma)\n";
  EXPECT_LT(std::abs(z), 3.0) << name;
}

TEST(FitCli, SparkRangeConvergesToTheTruthAndWritesItsFiles) {
  const fs::path out = FreshTempDir("cli_fit_spark");
  const CommandResult r = RunSixdof("fit problems/fit/spark_range/fit.toml --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string json = ReadFile(out / "fit.json");
  EXPECT_NE(json.find("\"termination\": \"CONVERGENCE\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"correlation\": ["), std::string::npos);
  EXPECT_NE(json.find("\"rms_normalized\""), std::string::npos);
  std::cout << "problem (a), spark range, joint fit of three shots:\n";
  const fs::path dir = SourceDir() / "problems/fit/spark_range";
  const ProblemSpec truth = LoadProblem(dir / "shot_1.toml");
  for (const char* path : {"aero.drag_coefficient", "aero.normal_force_slope_per_rad",
                           "aero.pitching_moment_slope_per_rad"}) {
    ExpectWithinThreeSigma(json, path, *GetScalar(truth, path));
  }
  ExpectWithinThreeSigma(json, "aero.pitch_damping_per_rad=aero.yaw_damping_per_rad",
                         truth.aero.pitch_damping_per_rad);
  for (const char* shot : {"shot_1", "shot_2", "shot_3"}) {
    const ProblemSpec p = LoadProblem(dir / (std::string(shot) + ".toml"));
    for (const char* path : {"initial.altitude_m", "initial.latitude_deg", "initial.velocity_east_mps",
                             "initial.velocity_north_mps", "initial.velocity_down_mps",
                             "initial.pitch_deg", "initial.yaw_deg", "initial.q_radps", "initial.r_radps"}) {
      ExpectWithinThreeSigma(json, path, *GetScalar(p, path), shot);
    }
    EXPECT_TRUE(fs::exists(out / "flights" / shot / "fitted.toml"));
    const CsvTable t = CsvTable::Read(out / "flights" / shot / "trajectory.csv");
    EXPECT_GT(t.rows(), 200u);
  }
  const CsvTable residuals = CsvTable::Read(out / "residuals.csv");
  EXPECT_EQ(residuals.rows(), 750u);
  EXPECT_TRUE(residuals.Has("normalized"));
  // The fitted problem runs as it is.
  const fs::path again = FreshTempDir("cli_fit_spark_run");
  const CommandResult run = RunSixdof("run " + (out / "flights/shot_2/fitted.toml").string() +
                                      " --quiet --out " + again.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(FitCli, GpsCoastConvergesAndReportsProgressOnStderr) {
  const fs::path out = FreshTempDir("cli_fit_coast");
  const CommandResult r = RunSixdof("fit problems/fit/gps_coast/fit.toml --verbose --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fit: solve 1 iteration   1: cost"), std::string::npos) << r.output;
  const std::string json = ReadFile(out / "fit.json");
  std::cout << "problem (b), GPS coast:\n";
  ExpectWithinThreeSigma(json, "aero.cx.scale", 1.0);
  ExpectWithinThreeSigma(json, "aero.clp.scale", 1.0);
  ExpectWithinThreeSigma(json, "aero.cldelta.constant", 4.0);
  // Deterministic: a second run writes the same bytes but for the wall time.
  const fs::path again = FreshTempDir("cli_fit_coast_again");
  ASSERT_EQ(RunSixdof("fit problems/fit/gps_coast/fit.toml --quiet --out " + again.string()).exit_code, 0);
  EXPECT_EQ(WithoutRunLines(ReadFile(again / "fit.json")), WithoutRunLines(json));
  EXPECT_EQ(ReadFile(again / "residuals.csv"), ReadFile(out / "residuals.csv"));
  EXPECT_EQ(ReadFile(again / "flights/coast/fitted.toml"), ReadFile(out / "flights/coast/fitted.toml"));
  // sixdof plot finds fit.json and draws measured vs fitted and the residuals per flight.
  SIXDOF_REQUIRE_GNUPLOT();
  const CommandResult plot = RunSixdof("plot " + out.string() + " --quiet");
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  for (const char* name : {"fit_coast_observables.png", "fit_coast_residuals.svg", "fit_coast_residuals.gp"}) {
    EXPECT_TRUE(fs::exists(out / "plots" / name)) << name;
  }
}

/// A measurement file with the program version of its comment line left out (provenance, not
/// data: "# sixdof measure 0.1.0: ..." -> "# sixdof measure: ...").
std::string WithoutVersion(std::string text) {
  const std::string key = "# sixdof measure ";
  const std::size_t at = text.find(key);
  if (at != std::string::npos) {
    const std::size_t colon = text.find(':', at);
    if (colon != std::string::npos) text.erase(at + key.size() - 1, colon - (at + key.size() - 1));
  }
  return text;
}

TEST(FitCli, TheMeasurementFilesAreReproducedByTheirSixdofMeasureCommands) {
  const fs::path out = FreshTempDir("cli_measure");
  // The commands of problems/fit/*/README.md, run from the problem folders.
  for (int shot = 1; shot <= 3; ++shot) {
    const std::string name = "shot_" + std::to_string(shot);
    const CommandResult r = RunCommand(
        "cd " + (SourceDir() / "problems/fit/spark_range").string() + " && " + CliPath().string() + " measure " + name + ".toml "
        "--columns range_longitudinal_m,range_latitudinal_m,altitude_m,aoa_deg,sideslip_deg "
        "--sigma 0.003,0.0015,0.0015,0.1,0.1 --every 0.005 --start 0.005 --end 0.25 --seed " +
        std::to_string(100 + shot) + " --quiet --out " + (out / (name + ".csv")).string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(WithoutVersion(ReadFile(out / (name + ".csv"))),
              WithoutVersion(ReadFile(SourceDir() / "problems/fit/spark_range" / (name + ".csv"))));
  }
  const CommandResult r = RunCommand(
      "cd " + (SourceDir() / "problems/fit/gps_coast").string() + " && " + CliPath().string() + " measure coast.toml "
      "--columns latitude_deg,longitude_deg,altitude_m,p_radps,q_radps,r_radps "
      "--sigma 2.7e-5,3.9e-5,5,0.2,0.2,0.2 --every 0.1,0.1,0.1,0.02,0.02,0.02 --start 0.02 "
      "--seed 7 --quiet --out " + (out / "coast.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(WithoutVersion(ReadFile(out / "coast.csv")),
            WithoutVersion(ReadFile(SourceDir() / "problems/fit/gps_coast/coast.csv")));
}

TEST(FitCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = FreshTempDir("cli_fit_bad");
  fs::copy(SourceDir() / "problems/fit/gps_coast", dir, fs::copy_options::recursive);
  std::ofstream(dir / "coast.csv") << "time_s,altitude_m,aoa_degs\n0.1,10,1\n";
  const fs::path out = dir / "out";
  CommandResult r = RunSixdof("fit " + (dir / "fit.toml").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("coast.csv:1: column 3 (aoa_degs) = aoa_degs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean aoa_deg?"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  r = RunSixdof("measure problems/fit/gps_coast/coast.toml --columns p_radps,mach --sigma 0.1,0.1,0.1 "
                "--every 0.1 --seed 1 --out " + (out / "m.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--sigma = 3 values: expected one standard deviation, or one per column (2)"),
            std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FitCli, ARankDeficientFitExitsThreeAndNamesTheParameter) {
  const fs::path dir = FreshTempDir("cli_fit_rank");
  fs::copy(SourceDir() / "problems/fit/gps_coast", dir, fs::copy_options::recursive);
  std::ofstream(dir / "fit.toml", std::ios::app)
      << "\n[[parameter]]\npath = \"aero.asymmetry_b_deg\"\ninitial = 0.0\n";  // no C_mdeltaA table
  const fs::path out = dir / "out";
  const CommandResult r = RunSixdof("fit " + (dir / "fit.toml").string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("rank deficient"), std::string::npos) << r.output;
  const std::string json = ReadFile(out / "fit.json");
  EXPECT_NE(json.find("\"unidentifiable_parameters\": [\n      \"aero.asymmetry_b_deg\""), std::string::npos) << json;
}

}  // namespace
}  // namespace sixdof::testing
