// Fit files: the shipped ones load; tied and per-flight parameters; bad files are named with
// file, line, key, value and expectation. Observation times from the dense output.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sixdof/core/error.h"
#include "sixdof/identification/fit_spec.h"
#include "sixdof/identification/observation_model.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/simulation/simulate.h"
#include "support/reference.h"
#include "support/run_command.h"
#include "unit/identification/fit_test_support.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

/// A folder with a small problem and measurement file, and the fit text `fit` beside them.
fs::path FitFolder(const std::string& tag, const std::string& fit) {
  const fs::path dir = FreshTempDir(tag);
  std::ofstream(dir / "p.toml") << "[vehicle]\nmass_kg = 1\ninertia_x_kgm2 = 1\ninertia_y_kgm2 = 1\n"
                                   "inertia_z_kgm2 = 1\n[aero]\nreference_area_m2 = 0.01\n"
                                   "drag_coefficient = 0.3\n[initial]\naltitude_m = 1000\n"
                                   "velocity_east_mps = 100\n[termination]\ntime_s = 2\n";
  std::ofstream(dir / "m.csv") << "time_s,altitude_m\n0.5,998.8\n1.0,995.1\n";
  std::ofstream(dir / "fit.toml") << fit;
  return dir;
}

std::string LoadIssues(const fs::path& dir) {
  try {
    LoadFitFile(dir / "fit.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kFlight = "[[flight]]\nproblem = \"p.toml\"\nmeasurements = \"m.csv\"\n";

TEST(FitFile, TheShippedProblemsLoad) {
  const FitSpec a = LoadFitFile(SourceDir() / "problems/fit/spark_range/fit.toml");
  EXPECT_EQ(a.name, "spark_range");
  ASSERT_EQ(a.flights.size(), 3u);
  EXPECT_EQ(a.flights[1].name, "shot_2");
  EXPECT_EQ(a.flights[0].sigma.at("aoa_deg"), 0.1);
  ASSERT_GE(a.parameters.size(), 4u);
  EXPECT_EQ(a.parameters[3].paths, (std::vector<std::string>{"aero.pitch_damping_per_rad", "aero.yaw_damping_per_rad"}));
  const FitSpec b = LoadFitFile(SourceDir() / "problems/fit/gps_coast/fit.toml");
  EXPECT_EQ(b.name, "gps_coast");
  EXPECT_EQ(b.parameters[0].path, "aero.cx.scale");
}

TEST(FitFile, DefaultsOptionsAndPerFlightInitialValues) {
  const fs::path dir = FitFolder("fit_file_ok",
      "[fit]\nsolver = \"dogleg\"\nloss = \"cauchy\"\nloss_scale = 2\nmax_iterations = 7\n"
      "[sigma]\naltitude_m = 0.5\n" + kFlight + "name = \"a\"\n" + kFlight + "name = \"b\"\n"
      "sigma = { altitude_m = 0.25 }\nset = [\"initial.velocity_east_mps=110\"]\n"
      "[[parameter]]\npath = \"aero.drag_coefficient\"\nlower = 0.0\n"
      "[[parameter]]\npath = \"initial.velocity_east_mps\"\nper_flight = true\n");
  const FitSpec s = LoadFitFile(dir / "fit.toml");
  EXPECT_EQ(s.name, dir.filename().string());  // the folder of a file named fit.toml
  EXPECT_EQ(s.options.solver, FitSolver::kDogleg);
  EXPECT_EQ(s.options.loss, RobustLoss::kCauchy);
  EXPECT_EQ(s.options.max_iterations, 7);
  EXPECT_EQ(s.flights[0].sigma.at("altitude_m"), 0.5);
  EXPECT_EQ(s.flights[1].sigma.at("altitude_m"), 0.25);
  EXPECT_EQ(s.parameters[0].initial, std::vector<double>{0.3});  // from the problem
  EXPECT_EQ(s.parameters[1].initial, (std::vector<double>{100.0, 110.0}));  // per flight, with set
}

TEST(FitFile, BadFitFilesAreNamedPrecisely) {
  std::string e = LoadIssues(FitFolder("fit_file_bad1",
      "[fit]\nsolvr = \"dogleg\"\n" + kFlight + "[[parameter]]\npath = \"aero.drag_coeficient\"\n"));
  EXPECT_NE(e.find("fit.toml:2: fit.solvr = \"dogleg\": expected one of:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean fit.solver?"), std::string::npos) << e;
  EXPECT_NE(e.find("fit.toml:7: parameter[1].path = \"aero.drag_coeficient\""), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean aero.drag_coefficient?"), std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad2", kFlight + "[[parameter]]\npath = \"aero.pitch_damping_per_rad\"\n"
                                                      "initial = 1.0\nlower = 2.0\n"));
  EXPECT_NE(e.find("fit.toml:6: parameter[1].initial = 1.0: expected an initial value "
                   "within the bounds [2.0, inf]"), std::string::npos) << e;

  // A parameter the problem does not use (the constant model has no cx table).
  e = LoadIssues(FitFolder("fit_file_bad3", kFlight + "[[parameter]]\npath = \"aero.cx.constant\"\ninitial = 1\n"));
  EXPECT_NE(e.find("a path that flight flight_1's problem (p.toml) uses"), std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad4", "[sigma]\naoa = 0.1\n" + kFlight +
                                                "[[parameter]]\npath = \"aero.drag_coefficient\"\n"));
  EXPECT_NE(e.find("sigma.aoa = 0.1: expected an observable"), std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad5", "[[parameter]]\npath = \"aero.drag_coefficient\"\n"));
  EXPECT_NE(e.find("one or more [[flight]] tables"), std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad6", "[[flight]]\nproblem = \"p.toml\"\nmeasurements = \"missing.csv\"\n"
                                            "[[parameter]]\npath = \"aero.drag_coefficient\"\n"));
  EXPECT_NE(e.find("missing.csv: expected an existing measurement file"), std::string::npos) << e;

  const fs::path late = FitFolder("fit_file_bad7", kFlight + "[[parameter]]\npath = \"aero.drag_coefficient\"\n");
  std::ofstream(late / "m.csv") << "time_s,altitude_m\n0.5,998.8\n2.5,995.1\n";
  e = LoadIssues(late);
  EXPECT_NE(e.find("m.csv:3: time_s = 2.5: expected a time within the flight of p.toml, from 0 to 2 s"),
            std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad8", kFlight + "[[parameter]]\npath = \"aero.drag_coefficient\"\n"
                                                      "initial = [0.1, 0.2]\n"));
  EXPECT_NE(e.find("with per_flight = true) an array of numbers, one per flight"), std::string::npos) << e;

  e = LoadIssues(FitFolder("fit_file_bad9", kFlight + "[[parameter]]\npath = \"integrator.max_steps\"\n"));
  EXPECT_NE(e.find("expected a real-valued problem path"), std::string::npos) << e;
}

TEST(ObservationTimes, SamplesAtRequestedTimesComeFromTheDenseOutputAtExactlyThoseTimes) {
  const ProblemSpec shot = CheapShot(1e-10);
  Scenario<double> s = BuildScenario<double>(shot);
  s.output.every_s = 0.01;
  const SimulationResult<double> regular = Simulate(s);
  s.output.times_s = {0.0, 0.00123, 0.01, 0.0456789, 0.12};
  const SimulationResult<double> merged = Simulate(s);
  // The regular samples are unchanged; the extra ones are interleaved in time order.
  ASSERT_EQ(merged.samples.size(), regular.samples.size() + 4);  // 0.0 is the initial sample
  for (std::size_t i = 1; i < merged.samples.size(); ++i) {
    EXPECT_GE(merged.samples[i].time_s, merged.samples[i - 1].time_s);
  }
  const PointRun<double> run = MakeFlightEvaluator(shot, {}, s.output.times_s).Run<double>({});
  ASSERT_TRUE(run.ok()) << run.message;
  const std::vector<OutputRow<double>>& rows = run.rows;
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[1][kColTime], 0.00123);
  EXPECT_EQ(rows[3][kColTime], 0.0456789);
  // Same state as the regular sample at 0.01 s (dense output vs step end: round-off).
  for (const TrajectorySample<double>& sample : regular.samples) {
    if (sample.time_s == 0.01) {
      EXPECT_NEAR(rows[2][kColAoa], CalcOutputRow(s.model, sample)[kColAoa], 1e-9);
    }
  }
  // Beyond the end of the flight: a clear failure, not a crash.
  const PointRun<double> beyond = MakeFlightEvaluator(shot, {}, {0.01, 0.5}).Run<double>({});
  EXPECT_EQ(beyond.status, PointStatus::kMissingSample);
  EXPECT_NE(beyond.message.find("before the measurement at t = 0.5 s"), std::string::npos) << beyond.message;
}

}  // namespace
}  // namespace sixdof::testing
