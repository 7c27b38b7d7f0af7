// Issue #15 item 9: a fit whose data cannot determine its parameters says so. The reproducer:
// problems/fit/gps_coast with only its latitude/longitude data (no body rates) gave
// cldelta.constant = 3205 +- 11577 (truth 4), clp.scale at its bound, correlation 0.9995, and
// exit 0 without a word. The rule is FitOptions' (identification/fit_identifiability.h).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

/// gps_coast with only the position columns of its measurements: a folder of its own.
fs::path PositionsOnlyFit(const std::string& tag, const std::string& extra_fit_keys) {
  const fs::path dir = FreshTempDir("identifiability_" + tag);
  const fs::path source = SourceDir() / "problems/fit/gps_coast";
  fs::copy_file(source / "coast.toml", dir / "coast.toml");
  std::istringstream csv(ReadFile(source / "coast.csv"));
  std::ofstream out(dir / "coast.csv");
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::string t, lat, lon;
    std::getline(cells, t, ',');
    std::getline(cells, lat, ',');
    std::getline(cells, lon, ',');
    if (!lat.empty()) out << t << ',' << lat << ',' << lon << '\n';  // rows with a position
  }
  std::string fit = ReadFile(source / "fit.toml");
  for (const std::string key : {"altitude_m = 5.0\n", "p_radps = 0.2\n", "q_radps = 0.2\n", "r_radps = 0.2\n"}) {
    fit.erase(fit.find(key), key.size());  // sigma of the columns it no longer has
  }
  fit.insert(fit.find("\n[sigma]"), extra_fit_keys);
  std::ofstream(dir / "fit.toml") << fit;
  return dir;
}

TEST(FitIdentifiability, UnidentifiableParametersAreReportedWithTheirCause) {
  const fs::path dir = PositionsOnlyFit("warn", "");
  const CommandResult run = RunSixdof("fit " + (dir / "fit.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;  // without strict_identifiability: warnings
  EXPECT_NE(run.output.find("identifiability: poorly_identified"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: poorly identified: aero.cldelta.constant = "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("exceeds fit.max_relative_std_error = 0.5"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("aero.clp.scale = 3 is at a bound"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("aero.clp.scale and aero.cldelta.constant are correlated 0.999"), std::string::npos)
      << run.output;
  const std::string json = ReadFile(dir / "out/fit.json");
  EXPECT_NE(json.find("\"identifiability\": {\n    \"status\": \"poorly_identified\""), std::string::npos) << json;
}

TEST(FitIdentifiability, StrictIdentifiabilityMakesItANumericalFailure) {
  const fs::path dir = PositionsOnlyFit("strict", "strict_identifiability = true\n");
  const CommandResult run =
      RunSixdof("fit " + (dir / "fit.toml").string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 3) << run.output;
  // Under --quiet the cause is still given, and the estimates are written.
  EXPECT_NE(run.output.find("poorly identified: aero.cldelta.constant"), std::string::npos) << run.output;
  EXPECT_NE(ReadFile(dir / "out/fit.json").find("\"status\": \"poorly_identified\""), std::string::npos);
}

TEST(FitIdentifiability, TheShippedFitsAreIdentified) {
  // The rule must not cry wolf on well-posed fits: gps_coast with all its data (clp.scale and
  // cldelta correlated 0.992, each within 0.2 %) and spark_range (offsets near zero judged by
  // their max_std_error).
  for (const std::string name : {"gps_coast", "spark_range"}) {
    const fs::path out = FreshTempDir("identifiability_" + name);
    const CommandResult run =
        RunSixdof("fit problems/fit/" + name + "/fit.toml --quiet --out " + out.string());
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(ReadFile(out / "fit.json").find("\"status\": \"identified\""), std::string::npos) << name;
  }
}

TEST(FitIdentifiability, TheThresholdsAreCheckedOnInput) {
  const fs::path dir = PositionsOnlyFit("bad", "max_correlation = 1.5\nmax_relative_std_error = -1\n");
  const CommandResult run = RunSixdof("fit " + (dir / "fit.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("fit.max_correlation = 1.5: expected"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("fit.max_relative_std_error = -1: expected"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace sixdof::testing
