// Peer cross-check of powered flight (issue #13) against RocketPy 1.13.0's whole flights of
// ../shared/reference/rocketpy (README there; metrics from <case>/case.json, both the released
// and the corrected RocketPy): the problems tests/validation/rocketpy/<case>.toml fly the same
// inputs (the reference's thrust.csv is copied beside them at test time), and rail exit,
// burnout and apogee are compared.
//
// Remaining model differences (so the gates are not tighter): lift is a Barrowman estimate,
// not RocketPy's per-surface normal forces; the state is the CG, RocketPy's the centre of dry
// mass (equal after burnout; rail travel is the body's in both); ISA through RocketPy's spline
// (+0.013 % in pressure at 668 m) against US 1976 exactly; Somigliana normal gravity against
// WGS-84 J2 gravitation on the rotating Earth; RocketPy leaves out the centrifugal term. The
// README's own 3-DOF estimate with these inputs gives a 0.3-0.4 % apogee spread; the gap
// between RocketPy's two variants is 0.11 % (apogee), the floor of "agreeing with RocketPy".

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sixdof/core/scalar.h"
#include "sixdof/problem/build_scenario.h"
#include "sixdof/problem/load_problem.h"
#include "sixdof/problem/problem_schema.h"
#include "sixdof/problem/validate_problem.h"
#include "sixdof/simulation/launch_frame.h"
#include "sixdof/simulation/output_row.h"
#include "sixdof/simulation/simulate.h"
#include "support/problem_derivatives.h"
#include "support/reference.h"

namespace sixdof {
namespace {

using testing::SourceDir;

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The number after "key": in the block of case.json that starts at "variant": {.
double CaseMetric(const std::string& json, const std::string& variant, const std::string& key) {
  const std::size_t block = json.find("\"" + variant + "\": {");
  EXPECT_NE(block, std::string::npos) << variant;
  const std::size_t at = json.find("\"" + key + "\":", block);
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(json.substr(json.find(':', at) + 1));
}

/// Output rows at the run's events, by name.
struct FlownCase {
  OutputRow<double> rail_exit, burnout, apogee;
  double launch_altitude_m = 0.0;  ///< RocketPy's heights are above the launch elevation
};

/// The case's problem with the reference's thrust.csv beside it (read in a temporary folder).
ProblemSpec LoadCase(const std::string& name, const std::filesystem::path& thrust_csv) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("sixdof_rocketpy_" + name + "_" +
       std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(SourceDir() / "tests/validation/rocketpy" / (name + ".toml"),
                             dir / "problem.toml",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(thrust_csv, dir / "thrust.csv",
                             std::filesystem::copy_options::overwrite_existing);
  const ProblemSpec spec = LoadProblem(dir / "problem.toml");
  std::filesystem::remove_all(dir);
  ValidateProblem(spec);
  return spec;
}

/// The run's event `name` (the last of that name), or nullptr.
template <typename T>
const EventRecord<T>* FindEvent(const SimulationResult<T>& result, const std::string& name) {
  const EventRecord<T>* found = nullptr;
  for (const EventRecord<T>& e : result.events) {
    if (e.name == name) found = &e;
  }
  return found;
}

FlownCase Fly(const std::string& name, const std::filesystem::path& thrust_csv) {
  const ProblemSpec spec = LoadCase(name, thrust_csv);
  const Scenario<double> scenario = BuildScenario<double>(spec);
  const SimulationResult<double> result = Simulate(scenario);
  EXPECT_TRUE(result.ok()) << result.message;
  const LaunchPoint<double> launch = CalcLaunchPoint(scenario.model, result);
  FlownCase flown;
  flown.launch_altitude_m = spec.initial.altitude_m;
  int found = 0;
  for (const EventRecord<double>& e : result.events) {
    const OutputRow<double> row =
        CalcOutputRow(scenario.model, TrajectorySample<double>{e.time_s, e.state, 0.0, e.stage}, launch);
    if (e.name == "rail_exit") flown.rail_exit = row, ++found;
    if (e.name == "burnout_1") flown.burnout = row, ++found;
    if (e.name == "apogee") flown.apogee = row, ++found;
  }
  EXPECT_EQ(found, 3) << "rail_exit, burnout_1 and apogee events";
  return flown;
}

void Compare(const std::string& name) {
  SIXDOF_REQUIRE_REFERENCE(dir, "reference/rocketpy/" + name);
  const std::string json = ReadText(dir / "case.json");
  const FlownCase f = Fly(name, dir / "thrust.csv");
  for (const std::string variant : {"released", "corrected"}) {
    SCOPED_TRACE(name + " against RocketPy " + variant);
    const auto metric = [&](const char* key) { return CaseMetric(json, variant, key); };
    // The deviations README's "Powered flight" table quotes.
    const auto percent = [&](double ours, const char* key) {
      return 100.0 * (ours / metric(key) - 1.0);
    };
    std::printf(
        "[ rocketpy ] %s vs %s: rail exit speed %+.3f %%, time %+.3f %%; burnout height "
        "%+.3f %%, speed %+.3f %%; apogee %+.3f %%, time %+.3f %%\n",
        name.c_str(), variant.c_str(), percent(f.rail_exit[kColSpeedEarth], "rail_exit_speed_m_s"),
        percent(f.rail_exit[kColTime], "rail_exit_time_s"),
        percent(f.burnout[kColAltitude] - f.launch_altitude_m, "burnout_altitude_agl_m"),
        percent(f.burnout[kColSpeedEarth], "burnout_speed_m_s"),
        percent(f.apogee[kColAltitude] - f.launch_altitude_m, "apogee_agl_m"),
        percent(f.apogee[kColTime], "apogee_time_s"));
    // Rail exit is 1-D (lift-free, equal in both variants): 0.5 % covers the atmosphere and
    // gravity models' differences at 0.3-0.5 s (measured: +0.16 % in speed, both cases).
    EXPECT_NEAR(f.rail_exit[kColSpeedEarth], metric("rail_exit_speed_m_s"),
                5e-3 * metric("rail_exit_speed_m_s"));
    EXPECT_NEAR(f.rail_exit[kColTime], metric("rail_exit_time_s"), 5e-3 * metric("rail_exit_time_s"));
    // Burnout: the README's gate of 0.3 % (measured: <= 0.08 %).
    EXPECT_NEAR(f.burnout[kColAltitude] - f.launch_altitude_m, metric("burnout_altitude_agl_m"),
                3e-3 * metric("burnout_altitude_agl_m"));
    EXPECT_NEAR(f.burnout[kColSpeedEarth], metric("burnout_speed_m_s"),
                3e-3 * metric("burnout_speed_m_s"));
    // Apogee: the README's 0.5 % gate (measured: -0.02 % / +0.09 % Valetudo, +0.15 % / +0.07 %
    // Calisto); its time, which depends on lift and weathercocking, within 0.5 % too.
    EXPECT_NEAR(f.apogee[kColAltitude] - f.launch_altitude_m, metric("apogee_agl_m"),
                5e-3 * metric("apogee_agl_m"));
    EXPECT_NEAR(f.apogee[kColTime], metric("apogee_time_s"), 5e-3 * metric("apogee_time_s"));
  }
}

TEST(RocketPyFlight, ValetudoRailExitBurnoutAndApogee) { Compare("valetudo"); }
TEST(RocketPyFlight, CalistoRailExitBurnoutAndApogee) { Compare("calisto"); }

/// Apogee altitude of the problem (the apogee event), with `seeds` carrying derivatives.
template <typename T>
T ApogeeAltitude(const ProblemSpec& spec, const ParameterSeeds<T>& seeds = {}) {
  const Scenario<T> scenario = BuildScenario<T>(spec, seeds);
  const SimulationResult<T> result = Simulate(scenario);
  EXPECT_TRUE(result.ok()) << result.message;
  const EventRecord<T>* apogee = FindEvent(result, "apogee");
  EXPECT_NE(apogee, nullptr);
  if (apogee == nullptr) return T(0.0);
  const OutputRow<T> row = CalcOutputRow(
      scenario.model, TrajectorySample<T>{T(apogee->time_s), apogee->state, 0.0, apogee->stage});
  return row[kColAltitude];
}

// The derivatives of apogee with respect to propellant mass and thrust scale (one Jet
// simulation: through the thrust, the mass flow, the grains' mass properties, the rail
// exit's switch with its saltation, and the apogee's location) against central differences
// of double simulations. At the apogee the vertical speed is zero, so the altitude's
// derivative at the located time is that of the maximum.
TEST(RocketPyFlight, ApogeeDerivativesMatchCentralDifferences) {
  SIXDOF_REQUIRE_REFERENCE(dir, "reference/rocketpy/valetudo");
  ProblemSpec spec = LoadCase("valetudo", dir / "thrust.csv");
  // The inertial position is 6.4e6 m: at the case's 1e-10 the runs' differences over a
  // central difference's 2h would swamp it; 1e-13 leaves 1e-6 m at the apogee.
  spec.integrator.relative_tolerance = spec.integrator.absolute_tolerance = 1e-13;
  const std::vector<std::string> paths = {"motor[1].propellant_mass_kg", "motor[1].thrust_scale"};
  const Jet apogee = ApogeeAltitude<Jet>(spec, testing::SeedPaths(spec, paths));
  for (int i = 0; i < 2; ++i) {
    const double cd = testing::CentralDifference(
        spec, paths[i], 1e-3 * *GetScalar(spec, paths[i]),
        [](const ProblemSpec& p) { return ApogeeAltitude<double>(p); });
    // Truncation h^2 f'''/6 ~ 1e-7 relative; the runs' differences (~1e-6 m) over 2h
    // add ~1e-6 relative (measured: 4e-7 and 2e-7): 1e-5 of the derivative.
    std::printf("[ rocketpy ] d apogee / d %s: AD %.9g, central difference %.9g\n",
                paths[i].c_str(), apogee.v[i], cd);
    EXPECT_NEAR(apogee.v[i], cd, 1e-5 * std::abs(cd)) << paths[i];
  }
  // The Jet run's values round differently (ulps in the right-hand side), so its steps differ.
  EXPECT_NEAR(apogee.a, ApogeeAltitude<double>(spec), 1e-9 * apogee.a);
}

}  // namespace
}  // namespace sixdof
