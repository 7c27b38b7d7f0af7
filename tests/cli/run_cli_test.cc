// The sixdof command as a user meets it: help, version, `run` outputs, bad input (exit 2,
// nothing written) and numerical failure (exit 3, status in summary.json).

#include <gtest/gtest.h>

#include <fstream>

#include "support/csv_table.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

const char* const kDemo = "problems/demo/finner_coast.toml";

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A small valid problem (drag sphere dropped for 2 s) to break in the error tests.
std::string SmallProblem(const std::string& extra_vehicle_lines = "") {
  return "[vehicle]\nmass_kg = 14.59\ninertia_x_kgm2 = 4.88\ninertia_y_kgm2 = 4.88\n"
         "inertia_z_kgm2 = 4.88\n" + extra_vehicle_lines +
         "[aero]\nreference_area_m2 = 0.0182\ndrag_coefficient = 0.1\n"
         "[initial]\naltitude_m = 9144.0\n[termination]\ntime_s = 2.0\n";
}

TEST(CliTest, VersionAndHelp) {
  const CommandResult version = RunSixdof("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("sixdof " SIXDOF_VERSION), std::string::npos) << version.output;
  const CommandResult help = RunSixdof("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("run"), std::string::npos);
  const CommandResult run_help = RunSixdof("run --help");
  EXPECT_EQ(run_help.exit_code, 0);
  EXPECT_NE(run_help.output.find("--set"), std::string::npos);
  EXPECT_NE(run_help.output.find("--out"), std::string::npos);
}

TEST(CliTest, RunWritesTheThreeFilesWithTheRequiredColumns) {
  const auto out = FreshTempDir("cli_run");
  const CommandResult r = RunSixdof(std::string("run ") + kDemo + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"trajectory.csv", "summary.json", "problem.resolved.toml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / name)) << name;
  }
  const CsvTable t = CsvTable::Read(out / "trajectory.csv");
  for (const char* column :
       {"time_s", "altitude_m", "latitude_deg", "longitude_deg", "velocity_north_mps",
        "velocity_east_mps", "velocity_down_mps", "speed_earth_mps", "airspeed_mps", "mach",
        "dynamic_pressure_pa", "flight_path_angle_deg", "azimuth_deg", "total_aoa_deg", "aoa_deg",
        "sideslip_deg", "aero_roll_deg", "roll_deg", "pitch_deg", "yaw_deg", "p_radps", "q_radps",
        "r_radps", "position_eci_x_m", "position_eci_y_m", "position_eci_z_m",
        "velocity_eci_x_mps", "velocity_eci_y_mps", "velocity_eci_z_mps", "force_body_x_n",
        "force_body_y_n", "force_body_z_n", "moment_body_x_nm", "moment_body_y_nm",
        "moment_body_z_nm", "roll_nonrolling_deg", "density_kgpm3", "pressure_pa",
        "temperature_k", "speed_of_sound_mps", "gravity_mps2", "aero_roll_rate_radps",
        "range_longitudinal_m", "range_latitudinal_m", "step_s", "north_m", "east_m", "up_m",
        "downrange_m", "crossrange_m", "ground_range_m"}) {
    EXPECT_TRUE(t.Has(column)) << column;
  }
  EXPECT_GT(t.rows(), 100u);
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"termination_reason\": \"altitude\""), std::string::npos);
  EXPECT_NE(summary.find("\"peak_total_aoa\""), std::string::npos);
  for (const char* key : {"\"flight_time_s\"", "\"apogee\"", "\"impact\"", "\"max_mach\"",
                          "\"max_dynamic_pressure_pa\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  }
  EXPECT_NE(summary.find("\"rhs_evaluations\""), std::string::npos);
  EXPECT_NE(summary.find("\"version\": \"" SIXDOF_VERSION "\""), std::string::npos);
}

TEST(CliTest, SameInputsGiveTheSameBytesAndTheResolvedProblemReproducesTheRun) {
  const auto a = FreshTempDir("cli_det_a");
  const auto b = FreshTempDir("cli_det_b");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --out " + a.string()).exit_code, 0);
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --out " + b.string()).exit_code, 0);
  EXPECT_EQ(ReadFile(a / "trajectory.csv"), ReadFile(b / "trajectory.csv"));
  const auto c = FreshTempDir("cli_det_c");
  const CommandResult again =
      RunSixdof("run " + (a / "problem.resolved.toml").string() + " --out " + c.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(a / "trajectory.csv"), ReadFile(c / "trajectory.csv"));
}

TEST(CliTest, SetOverridesAProblemScalar) {
  const auto base = FreshTempDir("cli_set_base");
  const auto changed = FreshTempDir("cli_set_changed");
  ASSERT_EQ(RunSixdof(std::string("run ") + kDemo + " --out " + base.string()).exit_code, 0);
  const CommandResult r = RunSixdof(std::string("run ") + kDemo + " --out " + changed.string() +
                                    " --set initial.altitude_m=500 --set aero.drag_coefficient=0.6");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CsvTable t = CsvTable::Read(changed / "trajectory.csv");
  EXPECT_NEAR(t.Column("altitude_m").front(), 500.0, 1e-6);
  const std::string resolved = ReadFile(changed / "problem.resolved.toml");
  EXPECT_NE(resolved.find("drag_coefficient = 0.6"), std::string::npos) << resolved;
}

TEST(CliTest, BadInputExitsWithTwoNamesTheKeyAndWritesNothing) {
  const auto dir = FreshTempDir("cli_bad");
  struct Case {
    std::string name, text, expect;
  } cases[] = {
      {"unknown_key.toml", SmallProblem("mass_kgg = 3\n"), "vehicle.mass_kgg"},
      {"wrong_type.toml", SmallProblem("").replace(SmallProblem("").find("14.59"), 5, "\"heavy\""),
       "vehicle.mass_kg"},
      {"negative_mass.toml", SmallProblem("").replace(SmallProblem("").find("14.59"), 5, "-1"),
       "vehicle.mass_kg"},
      {"triangle.toml",
       SmallProblem("").replace(SmallProblem("").find("inertia_x_kgm2 = 4.88"), 21, "inertia_x_kgm2 = 40"),
       "inertia"},
      {"missing.toml", "[vehicle]\nmass_kg = 1\n", "termination.time_s"},
  };
  for (const Case& c : cases) {
    const auto problem = dir / c.name;
    WriteText(problem, c.text);
    const auto out = dir / ("out_" + c.name);
    const CommandResult r = RunSixdof("run " + problem.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(c.name), std::string::npos) << r.output;  // names the file
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "partial output for " << c.name;
  }
  const CommandResult unknown_set =
      RunSixdof(std::string("run ") + kDemo + " --out " + (dir / "o").string() + " --set vehicle.mas=2");
  EXPECT_EQ(unknown_set.exit_code, 2) << unknown_set.output;
  EXPECT_NE(unknown_set.output.find("vehicle.mas"), std::string::npos);
  const CommandResult no_file = RunSixdof("run /nonexistent/problem.toml");
  EXPECT_EQ(no_file.exit_code, 2) << no_file.output;
  const CommandResult bad_flag = RunSixdof("run --no-such-flag");
  EXPECT_EQ(bad_flag.exit_code, 2) << bad_flag.output;
}

TEST(CliTest, NumericalFailureExitsWithThreeAndReportsTheStatus) {
  const auto out = FreshTempDir("cli_fail");
  const CommandResult r = RunSixdof(std::string("run ") + kDemo + " --out " + out.string() +
                                    " --set integrator.max_steps=5");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"max_steps\""), std::string::npos) << summary;
}

}  // namespace
}  // namespace sixdof::testing
