// `sixdof run` on powered problems (issue #13): bad thrust curves (inline and RASP .eng), a
// motor outside the body, a launcher with an initial pitch and a thrust file outside the
// problem's folder exit 2 with file:line: key = value: expected ..., writing nothing; a good
// run writes summary.json's events, rail_exit and burnout and the mass-property columns.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/csv_table.h"
#include "support/input_messages.h"
#include "support/run_command.h"
#include "support/summary_events.h"
#include "support/temp_dir.h"

namespace sixdof::testing {
namespace {

/// 8 kg dry, 0.4 kg of propellant 0.8 m aft of the dry CG, a 3 m rail at 85 deg on the default
/// rotating WGS-84 Earth; the thrust starts at 0, so the vehicle is held before lift-off.
const std::string kProblem = R"([vehicle]
mass_kg = 8.0
inertia_x_kgm2 = 0.01
inertia_y_kgm2 = 2.0
inertia_z_kgm2 = 2.0
cg_station_m = 0.0
aft_station_m = -1.0
nose_station_m = 1.0

[aero]
reference_area_m2 = 0.005
drag_coefficient = 0.5

[[motor]]
time_s = [0.0, 0.1, 1.5, 2.0]
thrust_n = [0.0, 400.0, 300.0, 0.0]
propellant_mass_kg = 0.4
nozzle_station_m = -1.0
propellant_station_m = -0.8

[launcher]
length_m = 3.0
elevation_deg = 85.0

[termination]
time_s = 30.0
altitude_m = 0.0
)";

const std::string kEng = "; a test motor\nT400 54 410 0 0.4 1.0 Test\n0.0 0.0\n0.1 400.0\n"
                         "1.5 300.0\n2.0 0.0\n";

/// The problem with its inline curve replaced by thrust_file = "<file>".
std::string WithThrustFile(const std::string& file) {
  return ReplaceFirst(ReplaceFirst(kProblem, "time_s = [0.0, 0.1, 1.5, 2.0]\n", ""),
                      "thrust_n = [0.0, 400.0, 300.0, 0.0]", "thrust_file = \"" + file + "\"");
}

/// "<name>:<line>:" with the line (from 1) of the first line of `text` holding `part`.
std::string At(const std::string& name, const std::string& text, const std::string& part) {
  const std::size_t at = text.find(part);
  EXPECT_NE(at, std::string::npos) << part;
  return name + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n')) + ":";
}

/// `sixdof run <problem>` exits 2, its output holds every part of `expected` (the file and
/// line, the key and value, what was expected), and no output folder is made.
void ExpectRefused(const std::filesystem::path& problem, const std::vector<std::string>& expected,
                   const std::string& flags = "") {
  const std::filesystem::path out = problem.parent_path() / ("out_" + problem.stem().string());
  const CommandResult r = RunSixdof("run " + problem.string() + " --out " + out.string() + flags);
  EXPECT_EQ(r.exit_code, 2) << problem << "\n" << r.output;
  for (const std::string& part : expected) EXPECT_TRUE(Contains(r.output, part)) << problem;
  EXPECT_FALSE(std::filesystem::exists(out)) << "output written for " << problem;
}

TEST(PoweredCliTest, BadInlineThrustCurvesAreNamedAtTheirLine) {
  const TempDir dir("powered_cli");
  const std::string negative_time =
      ReplaceFirst(kProblem, "time_s = [0.0, 0.1", "time_s = [-0.1, 0.1");
  ExpectRefused(dir.Write("negative_time.toml", negative_time),
                {At("negative_time.toml", negative_time, "time_s = [-0.1"),
                 "].time_s = [-0.1, 0.1, 1.5, 2.0]: expected an array of finite numbers >= 0 (s)"});
  const std::string repeated = ReplaceFirst(kProblem, "0.1, 1.5, 2.0]", "0.1, 0.1, 2.0]");
  ExpectRefused(dir.Write("repeated_time.toml", repeated),
                {At("repeated_time.toml", repeated, "time_s = [0.0, 0.1, 0.1"),
                 "].time_s[3] = 0.1: expected a time after the previous point's 0.1 s"});
  const std::string decreasing = ReplaceFirst(kProblem, "0.1, 1.5, 2.0]", "0.1, 0.05, 2.0]");
  ExpectRefused(dir.Write("decreasing_time.toml", decreasing),
                {At("decreasing_time.toml", decreasing, "time_s = [0.0, 0.1, 0.05"),
                 "].time_s[3] = 0.05: expected a time after the previous point's 0.1 s"});
  const std::string negative_thrust = ReplaceFirst(kProblem, "400.0, 300.0", "400.0, -300.0");
  ExpectRefused(dir.Write("negative_thrust.toml", negative_thrust),
                {At("negative_thrust.toml", negative_thrust, "thrust_n = "),
                 "].thrust_n = [0.0, 400.0, -300.0, 0.0]: expected an array of finite numbers >= 0 (N)"});
}

TEST(PoweredCliTest, BadRaspEngFilesAreNamedAtTheirLine) {
  const TempDir dir("powered_cli");
  dir.Write("negative.eng", ReplaceFirst(kEng, "1.5 300.0", "1.5 -300.0"));
  ExpectRefused(dir.Write("negative_eng.toml", WithThrustFile("negative.eng")),
                {"negative.eng:5: thrust_n[3] = -300: expected a thrust >= 0 N"});
  dir.Write("malformed.eng", ReplaceFirst(kEng, "0.1 400.0", "0.1 400.0 12"));
  ExpectRefused(dir.Write("malformed_eng.toml", WithThrustFile("malformed.eng")),
                {"malformed.eng:4: '0.1 400.0 12': expected two numbers: time (s) and thrust (N)"});
  dir.Write("good.eng", kEng);  // the same problem with a good file runs
  const CommandResult r = RunSixdof("run " + dir.Write("good_eng.toml", WithThrustFile("good.eng")).string() +
                                    " --quiet --out " + dir.Path("out_good").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(PoweredCliTest, MotorOutsideTheBodyIsNamedAtItsLine) {
  const TempDir dir("powered_cli");
  const std::string aft = ReplaceFirst(kProblem, "nozzle_station_m = -1.0", "nozzle_station_m = -1.5");
  ExpectRefused(dir.Write("aft_of_body.toml", aft),
                {At("aft_of_body.toml", aft, "nozzle_station_m = -1.5"),
                 "].nozzle_station_m = -1.5: expected a station within the body, from "
                 "vehicle.aft_station_m = -1.0 to vehicle.nose_station_m = 1.0 m"});
  // A second motor forward of the nose: its own line, not the first motor's.
  const std::string two = kProblem + "\n[[motor]]\ntime_s = [0.0, 1.0]\nthrust_n = [100.0, 100.0]\n"
                                     "propellant_mass_kg = 0.1\nnozzle_station_m = 1.5\n";
  ExpectRefused(dir.Write("second_motor.toml", two),
                {At("second_motor.toml", two, "nozzle_station_m = 1.5"),
                 "].nozzle_station_m = 1.5: expected a station within the body"});
}

TEST(PoweredCliTest, LauncherWithAnInitialPitchIsRefused) {
  const TempDir dir("powered_cli");
  const std::string text = kProblem + "\n[initial]\npitch_deg = 80.0\n";
  ExpectRefused(dir.Write("launcher_pitch.toml", text),
                {At("launcher_pitch.toml", text, "pitch_deg = 80.0"),
                 "initial.pitch_deg = 80.0: expected 0 (left out) with a [launcher]"});
}

TEST(PoweredCliTest, ThrustFileOutsideTheProblemFolderNeedsAllowOutsidePaths) {
  const TempDir dir("powered_cli");
  dir.Write("outside.eng", kEng);
  std::filesystem::create_directories(dir.Path("problem"));
  const std::string text = WithThrustFile("../outside.eng");
  const std::filesystem::path problem = dir.Write("problem/outside_file.toml", text);
  ExpectRefused(problem, {At("outside_file.toml", text, "thrust_file"),
                          "].thrust_file = \"../outside.eng\": expected a file inside",
                          "--allow-outside-paths"});
  const CommandResult allowed = RunSixdof("run " + problem.string() + " --quiet --out " +
                                          dir.Path("out_allowed").string() + " --allow-outside-paths");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
}

TEST(PoweredCliTest, PoweredRunWritesEventsAndMassColumns) {
  const TempDir dir("powered_cli");
  const CommandResult r = RunSixdof("run " + dir.Write("good.toml", kProblem).string() +
                                    " --quiet --out " + dir.Path("out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = ReadFile(dir.Path("out") / "summary.json");
  for (const char* part : {"\"events\": [", "\"rail_exit\": {", "\"burnout\": {",
                           "\"name\": \"lift_off\"", "\"name\": \"rail_exit\"",
                           "\"name\": \"burnout_1\"", "\"name\": \"apogee\""}) {
    EXPECT_TRUE(Contains(summary, part));
  }
  const CsvTable t = CsvTable::Read(dir.Path("out") / "trajectory.csv");
  for (const char* column : {"thrust_n", "mass_kg", "cg_station_m", "inertia_x_kgm2",
                             "inertia_y_kgm2", "inertia_z_kgm2"}) {
    ASSERT_TRUE(t.Has(column)) << column;
  }
  // 8.4 kg at ignition with the CG at 0.4 (-0.8) / 8.4; the dry vehicle after burnout (2 s).
  EXPECT_NEAR(t.Column("mass_kg").front(), 8.4, 1e-12);
  EXPECT_NEAR(t.Column("cg_station_m").front(), -0.32 / 8.4, 1e-12);
  EXPECT_NEAR(t.Column("mass_kg").back(), 8.0, 1e-12);
  EXPECT_NEAR(t.Column("cg_station_m").back(), 0.0, 1e-12);
  EXPECT_NEAR(t.Column("inertia_x_kgm2").back(), 0.01, 1e-12);
  const std::vector<double>& thrust = t.Column("thrust_n");
  EXPECT_NEAR(*std::max_element(thrust.begin(), thrust.end()), 400.0, 1e-9);  // sampled at 0.1 s
  EXPECT_EQ(thrust.back(), 0.0);
}

TEST(PoweredCliTest, EventsComeInFlightOrderAndApogeeIsTheFlightsHighestPoint) {
  const TempDir dir("powered_cli");
  const CommandResult r = RunSixdof("run " + dir.Write("good.toml", kProblem).string() +
                                    " --quiet --out " + dir.Path("out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = ReadFile(dir.Path("out") / "summary.json");
  const double lift_off = EventTime(summary, "lift_off"), exit = EventTime(summary, "rail_exit");
  const double burnout = EventTime(summary, "burnout_1"), apogee = EventTime(summary, "apogee");
  EXPECT_LT(lift_off, exit);
  EXPECT_LT(exit, burnout);
  EXPECT_NEAR(burnout, 2.0, 1e-12);
  EXPECT_LT(burnout, apogee);
  // The apogee event is where the vertical speed falls through 0: within a sample spacing
  // (0.1 s) of the highest sample of trajectory.csv.
  const CsvTable t = CsvTable::Read(dir.Path("out") / "trajectory.csv");
  const std::vector<double>& h = t.Column("altitude_m");
  const std::size_t top = static_cast<std::size_t>(std::max_element(h.begin(), h.end()) - h.begin());
  EXPECT_NEAR(apogee, t.Column("time_s")[top], 0.1);
}

TEST(PoweredCliTest, TheResolvedCopyOfALauncherProblemRunsToTheSameTrajectory) {
  const TempDir dir("powered_cli");
  const CommandResult first = RunSixdof("run " + dir.Write("good.toml", kProblem).string() +
                                        " --quiet --out " + dir.Path("a").string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const CommandResult again = RunSixdof("run " + (dir.Path("a") / "problem.resolved.toml").string() +
                                        " --quiet --out " + dir.Path("b").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir.Path("a") / "trajectory.csv"), ReadFile(dir.Path("b") / "trajectory.csv"));
}

TEST(PoweredCliTest, SetReachesAMotorByItsNumber) {
  const TempDir dir("powered_cli");
  const std::string problem = dir.Write("good.toml", kProblem).string();
  const CommandResult base = RunSixdof("run " + problem + " --quiet --out " + dir.Path("a").string());
  const CommandResult scaled = RunSixdof("run " + problem + " --set motor[1].thrust_scale=1.2" +
                                         " --quiet --out " + dir.Path("b").string());
  ASSERT_EQ(base.exit_code, 0) << base.output;
  ASSERT_EQ(scaled.exit_code, 0) << scaled.output;
  // More thrust, a higher apogee.
  EXPECT_GT(EventTime(ReadFile(dir.Path("b") / "summary.json"), "apogee"),
            EventTime(ReadFile(dir.Path("a") / "summary.json"), "apogee"));
  // A motor the problem does not have: exit 2, named, nothing written.
  const CommandResult missing = RunSixdof("run " + problem + " --set motor[2].thrust_scale=1.2" +
                                          " --out " + dir.Path("c").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(Contains(missing.output, "--set motor[2].thrust_scale = 1.2"));
  EXPECT_TRUE(Contains(missing.output, "which has 1 (numbered from 1)"));
  EXPECT_FALSE(std::filesystem::exists(dir.Path("c")));
}

}  // namespace
}  // namespace sixdof::testing
