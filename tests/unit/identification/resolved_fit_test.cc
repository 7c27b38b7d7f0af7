// The fit file through the input machinery: the resolved copy of every shipped fit reads back
// as the same spec (each flight's problem inline), an inline [flight.base] keeps its lines,
// and unknown keys are found in every table.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "sixdof/core/error.h"
#include "sixdof/identification/fit_schema.h"
#include "sixdof/input/schema_writer.h"
#include "sixdof/problem/problem_schema.h"
#include "support/input_messages.h"
#include "support/input_policy.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

bool SameMeasurements(const MeasurementSet& a, const MeasurementSet& b) {
  const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    return std::equal(x.begin(), x.end(), y.begin(), y.end(), [](double u, double v) {
      return (std::isnan(u) && std::isnan(v)) || u == v;
    });
  };
  if (!same(a.time_s, b.time_s) || a.columns.size() != b.columns.size()) return false;
  for (std::size_t i = 0; i < a.columns.size(); ++i) {
    if (a.columns[i].name != b.columns[i].name || !same(a.columns[i].values, b.columns[i].values) ||
        !same(a.columns[i].sigma, b.columns[i].sigma)) {
      return false;
    }
  }
  return true;
}

class ShippedFit : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedFit, ResolvedCopyReadsBackTheSameSpec) {
  const FitSpec spec = LoadFitFile(SourceDir() / "problems/fit" / GetParam() / "fit.toml");
  const std::string text = FormatResolvedFit(spec);
  EXPECT_EQ(text.find("\nproblem ="), std::string::npos) << text;  // the problems are inline
  EXPECT_NE(text.find("\n[flight.base.vehicle]\n"), std::string::npos) << text;
  // Read from elsewhere: the measurement files are named by absolute path, which the
  // default policy refuses (--allow-outside-paths).
  const fs::path elsewhere = FreshTempDir("resolved_fit");
  EXPECT_THROW(ParseFitFile(text, (elsewhere / "fit.resolved.toml").string(), elsewhere), InputError);
  const AllowOutsidePaths absolute_measurement_paths;
  const FitSpec again = ParseFitFile(text, (elsewhere / "fit.resolved.toml").string(), elsewhere);
  EXPECT_EQ(JoinItems(DifferingFitPaths(spec, again)), "");
  ASSERT_EQ(again.flights.size(), spec.flights.size());
  for (std::size_t i = 0; i < spec.flights.size(); ++i) {
    EXPECT_EQ(JoinItems(DifferingPaths(ProblemSchema(), &spec.flights[i].problem,
                                       &again.flights[i].problem)),
              "");
    EXPECT_TRUE(SameMeasurements(spec.flights[i].measurements, again.flights[i].measurements));
    EXPECT_EQ(again.flights[i].sigma, spec.flights[i].sigma);
  }
  EXPECT_EQ(again.name, spec.name);
  EXPECT_EQ(again.flights[0].problem_file,
            (elsewhere / "fit.resolved.toml").string() + " [flight[1].base]");
  // The comparison would see a changed option, sigma or problem.
  FitSpec other = again;
  other.options.loss_scale += 1.0;
  other.flights.front().sigma.begin()->second *= 2.0;
  other.flights.front().problem.vehicle.mass_kg *= 2.0;
  EXPECT_EQ(JoinItems(DifferingFitPaths(spec, other)),
            "fit.loss_scale flight[1].sigma flight[1].base.vehicle.mass_kg ");
}

INSTANTIATE_TEST_SUITE_P(All, ShippedFit, ::testing::Values("spark_range", "gps_coast"));

/// A folder with a measurement file and the fit text `fit` beside it.
fs::path FitFolder(const std::string& tag, const std::string& fit) {
  const fs::path dir = FreshTempDir(tag);
  std::ofstream(dir / "m.csv") << "time_s,altitude_m\n0.5,998.8\n1.0,995.1\n";
  std::ofstream(dir / "fit.toml") << fit;
  return dir;
}

std::string Messages(const fs::path& dir) {
  try {
    LoadFitFile(dir / "fit.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Line numbers matter: the tests check them.
const std::string kInlineFlight =
    "[[flight]]\n"                         // 1
    "measurements = \"m.csv\"\n"           // 2
    "[flight.base.vehicle]\n"              // 3
    "mass_kg = 1\n"                        // 4
    "inertia_x_kgm2 = 1\n"                 // 5
    "inertia_y_kgm2 = 1\n"                 // 6
    "inertia_z_kgm2 = 1\n"                 // 7
    "[flight.base.aero]\n"                 // 8
    "reference_area_m2 = 0.01\n"           // 9
    "drag_coefficient = 0.3\n"             // 10
    "[flight.base.initial]\n"              // 11
    "altitude_m = 1000\n"                  // 12
    "velocity_east_mps = 100\n"            // 13
    "[flight.base.termination]\n"          // 14
    "time_s = 2\n"                         // 15
    "[[parameter]]\n"                      // 16
    "path = \"aero.drag_coefficient\"\n";  // 17

std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  return ReplaceFirst(text, from, to);
}

TEST(FitFileSchema, InlineFlightProblemKeepsItsLines) {
  const fs::path ok = FitFolder("fit_inline_ok", kInlineFlight);
  const FitSpec spec = LoadFitFile(ok / "fit.toml");
  ASSERT_EQ(spec.flights.size(), 1u);
  EXPECT_EQ(spec.flights[0].problem.aero.drag_coefficient, 0.3);
  EXPECT_EQ(spec.parameters[0].initial, std::vector<double>{0.3});
  const fs::path bad =
      FitFolder("fit_inline_bad", Replace(kInlineFlight, "mass_kg = 1", "mass_kg = -1"));
  EXPECT_EQ(Messages(bad), (bad / "fit.toml").string() +
                               ":4: flight[1].base.vehicle.mass_kg = -1.0: expected > 0 "
                               "(kg)");
  const fs::path typo =
      FitFolder("fit_inline_typo", Replace(kInlineFlight, "altitude_m = 1000", "altitud_m = 1000"));
  EXPECT_NE(Messages(typo).find("fit.toml:12: flight[1].base.initial.altitud_m = 1000: expected "
                                "one of: type, time_s, latitude_deg, longitude_deg, altitude_m,"),
            std::string::npos)
      << Messages(typo);
  EXPECT_NE(Messages(typo).find("did you mean flight[1].base.initial.altitude_m?"),
            std::string::npos);
}

TEST(FitFileSchema, UnknownKeysInEveryTableAndMissingTables) {
  const fs::path dir = FitFolder(
      "fit_unknown", Replace(kInlineFlight, "measurements = \"m.csv\"", "measurments = \"m.csv\"") +
                         "lowr = 0\n[sigma]\naoa_dg = 0.1\n");
  const std::string e = Messages(dir);
  EXPECT_NE(e.find("fit.toml:1: flight[1].measurements (missing): expected a measurement file "
                   "(CSV); required"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("fit.toml:2: flight[1].measurments = \"m.csv\": expected one of: name, "
                   "problem, measurements, set, [flight.sigma], [flight.base]; did you mean "
                   "flight[1].measurements?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("fit.toml:18: parameter[1].lowr = 0: expected one of: path, per_flight, "
                   "initial, lower, upper, max_std_error; did you mean parameter[1].lower?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("fit.toml:20: sigma.aoa_dg = 0.1: expected an observable"), std::string::npos)
      << e;
  EXPECT_NE(e.find("did you mean sigma.aoa_deg?"), std::string::npos) << e;
  EXPECT_NE(Messages(FitFolder("fit_no_parameter", "[[flight]]\nmeasurements = \"m.csv\"\n"))
                .find("fit.toml: parameter (missing): expected one or more [[parameter]] tables "
                      "with a path; required"),
            std::string::npos);
}

}  // namespace
}  // namespace sixdof::testing
