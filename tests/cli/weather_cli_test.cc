// `sixdof run` with weather input (issue #14 item 5): the shipped sounding problem runs and
// its resolved copy repeats it byte for byte; a sounding sampled from US 1976 flies the US 1976
// run's density to 1e-6 (to round-off, in fact) along the whole trajectory; bad sounding and
// wind files exit 2 naming the file, line, column and value, writing nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sixdof/environment/sounding.h"
#include "sixdof/environment/us1976.h"
#include "sixdof/problem/weather_files.h"
#include "support/csv_table.h"
#include "support/input_messages.h"
#include "support/reference.h"
#include "support/run_command.h"
#include "support/temp_dir.h"

namespace sixdof::testing {
namespace {

/// `sixdof run <problem>` exits 2, its output holds every part of `expected`, and no output
/// folder is made.
void ExpectRefused(const std::filesystem::path& problem, const std::vector<std::string>& expected) {
  const std::filesystem::path out = problem.parent_path() / ("out_" + problem.stem().string());
  const CommandResult r = RunSixdof("run " + problem.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << problem << "\n" << r.output;
  for (const std::string& part : expected) EXPECT_TRUE(Contains(r.output, part)) << problem;
  EXPECT_FALSE(std::filesystem::exists(out)) << "output written for " << problem;
}

/// The demo coast with `atmosphere` (and maybe [wind]) instead of its [atmosphere] section.
std::string Demo(const std::string& atmosphere) {
  const std::string text = ReadFile(SourceDir() / "problems/demo/finner_coast.toml");
  return ReplaceFirst(text, "[atmosphere]\nmodel = \"us1976\"\n", atmosphere);
}

TEST(WeatherCliTest, ShippedSoundingProblemRunsAndRepeatsFromItsResolvedCopy) {
  const TempDir dir("weather_cli");
  const CommandResult r = RunSixdof("run problems/weather/finner_sounding.toml --quiet --out " +
                                    dir.Path("run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string resolved = ReadFile(dir.Path("run/problem.resolved.toml"));
  EXPECT_TRUE(Contains(resolved, "[atmosphere.sounding]\n# Read from "));
  EXPECT_TRUE(Contains(ReadFile(dir.Path("run/summary.json")), "\"status\": \"completed\""));
  const CsvTable t = CsvTable::Read(dir.Path("run/trajectory.csv"));
  // The first sample, 1 m above the station: the sounding model there (the levels as read).
  const SoundingSpec levels =
      ReadSoundingFile(SourceDir() / "problems/weather/synthetic_sounding.txt", "s.txt");
  const SoundingAtmosphere atmosphere({levels.geopotential_height_m, levels.pressure_pa,
                                       levels.temperature_k, levels.vapour_pressure_pa},
                                      5000.0);
  // The launch height comes back from Earth-fixed coordinates to ~1e-9 m (the round-off of a
  // position 6.4e6 m from the centre), which moves the density by ~1e-13 relative.
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
  EXPECT_PRED2(near, t.Column("density_kgpm3").front(), atmosphere.Calc(11.0).density_kgpm3);
  EXPECT_PRED2(near, t.Column("speed_of_sound_mps").front(),
               atmosphere.Calc(11.0).speed_of_sound_mps);
  EXPECT_NEAR(t.Column("altitude_m").back(), 11.0, 1e-6);  // back at the launch height
  const CommandResult again = RunSixdof("run " + dir.Path("run/problem.resolved.toml").string() +
                                        " --quiet --out " + dir.Path("again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir.Path("again/trajectory.csv")), ReadFile(dir.Path("run/trajectory.csv")));
}

TEST(WeatherCliTest, BelowTheLowestLevelTheRunStops) {
  const TempDir dir("weather_cli");
  const CommandResult r = RunSixdof("run problems/weather/finner_sounding.toml --quiet --set "
                                    "termination.altitude_m=0 --out " + dir.Path("run").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(Contains(ReadFile(dir.Path("run/summary.json")),
                       "\"status\": \"outside_atmosphere_model\""));
}

TEST(WeatherCliTest, SoundingSampledFromUs1976FliesTheUs1976Density) {
  const TempDir dir("weather_cli");
  // Every 100 m' of geopotential height from -1 to 30 km': the standard's layer breakpoints
  // (0, 11, 20 km') are levels, so T is linear in H between levels as in the standard.
  std::string csv = "geopotential_height_m,pressure_pa,temperature_k\n";
  for (int k = -10; k <= 300; ++k) {
    const double h = 100.0 * k;
    const AirProperties<double> air = CalcUs1976(GeometricFromGeopotentialM(h));
    char row[96];
    std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g\n", h, air.pressure_pa, air.temperature_k);
    csv += row;
  }
  dir.Write("us1976.csv", csv);
  const std::string sounding = "[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
                               "file = \"us1976.csv\"\n";
  // Shot steeply at 2550 m/s (apogee above the sounding's 30.1 km top: through the blend into
  // US 1976 and back).
  const auto problem = [&](const std::string& atmosphere) {
    std::string text = Demo(atmosphere);
    text = ReplaceFirst(text, "velocity_north_mps = 578.4", "velocity_north_mps = 500.0");
    text = ReplaceFirst(text, "velocity_down_mps = -578.4", "velocity_down_mps = -2500.0");
    return ReplaceFirst(text, "pitch_deg = 45.0", "pitch_deg = 78.690067525979785");
  };
  const auto run = [&](const std::string& name, const std::string& text) {
    const CommandResult r = RunSixdof("run " + dir.Write(name + ".toml", text).string() +
                                      " --quiet --out " + dir.Path(name).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return CsvTable::Read(dir.Path(name + "/trajectory.csv"));
  };
  const CsvTable a = run("sounding", problem(sounding));
  const CsvTable b = run("standard", problem("[atmosphere]\nmodel = \"us1976\"\n"));
  ASSERT_EQ(a.rows(), b.rows());
  const std::vector<double>& ra = a.Column("density_kgpm3");
  const std::vector<double>& rb = b.Column("density_kgpm3");
  double worst = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) worst = std::max(worst, std::abs(ra[i] / rb[i] - 1.0));
  const auto& altitude = b.Column("altitude_m");
  std::printf("US 1976 sampled at 100 m' vs US 1976: %zu samples to %.0f m, worst relative density "
              "difference %.2e\n", ra.size(), *std::max_element(altitude.begin(), altitude.end()), worst);
  EXPECT_GT(*std::max_element(altitude.begin(), altitude.end()), 35000.0);
  EXPECT_LT(worst, 1e-6);  // the gate
  EXPECT_LT(worst, 1e-10);  // what it is: round-off (grown along the trajectory)
}

TEST(WeatherCliTest, BadSoundingAndWindFilesAreNamedAtTheirLine) {
  const TempDir dir("weather_cli");
  dir.Write("bad.csv", "geopotential_height_m,pressure_hpa,temperature_c,relative_humidity_pct\n"
                       "0,1013,15,50\n500,950,12,120\n1000,960,9,40\n");
  const std::string with_bad = "[atmosphere]\nmodel = \"sounding\"\n[atmosphere.sounding]\n"
                               "file = \"bad.csv\"\n";
  ExpectRefused(dir.Write("bad_sounding.toml", Demo(with_bad)),
                {"bad.csv:3: sounding column relative_humidity_pct = 120: expected a relative "
                 "humidity from 0 to 100 %"});
  dir.Write("bad_order.csv", "geopotential_height_m,pressure_hpa,temperature_c\n"
                             "0,1013,15\n500,950,12\n1000,960,9\n");
  ExpectRefused(dir.Write("bad_order.toml", Demo(ReplaceFirst(with_bad, "bad.csv", "bad_order.csv"))),
                {"bad_order.csv:4: sounding column pressure_hpa = 960: expected a pressure below "
                 "the level before's (pressure falls with height) (line 3: 950)"});
  dir.Write("bad_wind.csv", "altitude_m,speed_mps,from_azimuth_deg\n0,3,90\n100,-2,90\n");
  ExpectRefused(dir.Write("bad_wind.toml", Demo("[atmosphere]\nmodel = \"us1976\"\n[wind]\n"
                                                "model = \"table\"\nfile = \"bad_wind.csv\"\n")),
                {"bad_wind.csv:3: wind column speed_mps = -2: expected a wind speed >= 0"});
  const std::filesystem::path sub = dir.Path("sub");
  std::filesystem::create_directories(sub);
  const std::string outside = ReplaceFirst(with_bad, "bad.csv", "../bad_order.csv");
  std::ofstream(sub / "outside.toml") << Demo(outside);
  ExpectRefused(sub / "outside.toml",
                {"atmosphere.sounding.file = \"../bad_order.csv\": expected a file inside"});
}

}  // namespace
}  // namespace sixdof::testing
