// Issue #10 item 1, robustness of the one input machinery: what a key holds is never shown
// as "(missing)", a mistyped table section gets a suggestion, a UTF-8 byte-order mark is not
// part of a name, a NUL byte does not cut a message short, and a --set value cannot smuggle
// in more TOML.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sixdof/core/error.h"
#include "sixdof/identification/fit_spec.h"
#include "sixdof/identification/measurements.h"
#include "sixdof/optimization/load_optimization.h"
#include "sixdof/problem/load_problem.h"
#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

const std::string kProblem =
    "[vehicle]\nmass_kg = 1.6\ninertia_x_kgm2 = 1.9e-4\ninertia_y_kgm2 = 1.2e-2\n"
    "inertia_z_kgm2 = 1.2e-2\n[aero]\nmodel = \"nol\"\nreference_area_m2 = 7e-4\n"
    "reference_length_m = 0.03\n[initial]\naltitude_m = 10\nvelocity_east_mps = 300\n"
    "[termination]\ntime_s = 0.2\n";

/// The whole message of a call that must fail with an InputError, as the CLI prints it.
template <class F>
std::string What(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();  // a C string: cut at a NUL byte
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::string ProblemMessage(const std::string& text, const std::vector<std::string>& set = {}) {
  return What([&] { ParseProblem(text, "case.toml", set); });
}

TEST(InputRobustness, APresentKeyIsNeverShownAsMissing) {
  // In a table section: an unknown key and a key of the wrong type.
  const std::string table = ProblemMessage(kProblem + "[aero.cx]\nconstant = 1\nfil = 3\n");
  EXPECT_NE(table.find("aero.cx.fil = 3: expected one of: file,"), std::string::npos) << table;
  EXPECT_EQ(table.find("(missing)"), std::string::npos) << table;
  const std::string typed = ProblemMessage(kProblem + "[aero.cx]\nfile = 3\n");
  EXPECT_NE(typed.find("aero.cx.file = 3: expected a string"), std::string::npos) << typed;
  EXPECT_EQ(typed.find("(missing)"), std::string::npos) << typed;
  // An empty string, an empty array and an empty table are values too.
  const std::string empty = ProblemMessage(kProblem + "[earth]\nmodl = \"\"\nmodel = []\nx = {}\n");
  EXPECT_NE(empty.find("earth.modl = \"\": expected"), std::string::npos) << empty;
  EXPECT_NE(empty.find("earth.model = []: expected one of"), std::string::npos) << empty;
  EXPECT_NE(empty.find("earth.x = {}: expected"), std::string::npos) << empty;
  EXPECT_EQ(empty.find("(missing)"), std::string::npos) << empty;
  // The optimization file: an unknown table in an array item.
  const std::string opt = What([&] {
    ParseOptimization(
        "[optimization]\nproblem = \"p.toml\"\n[[variables]]\npath = \"x\"\n"
        "[variables.extra]\n",
        "opt.toml");
  });
  EXPECT_NE(opt.find("opt.toml:5: variables[1].extra = [variables.extra]: expected one of: "),
            std::string::npos)
      << opt;
}

TEST(InputRobustness, AMistypedTableSectionGetsASuggestion) {
  const std::string message = ProblemMessage(kProblem + "[aero.cq]\nconstant = 1\n");
  EXPECT_NE(message.find("case.toml:15: aero.cq = [aero.cq]: expected one of: model, "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("[aero.cx], [aero.cxp]"), std::string::npos) << message;
  EXPECT_NE(message.find("; did you mean [aero.cx]?"), std::string::npos) << message;
  const std::string deviation =
      ProblemMessage(kProblem + "[atmosphere.density_deviaton]\nconstant = 0\n");
  EXPECT_NE(deviation.find("did you mean [atmosphere.density_deviation]?"), std::string::npos)
      << deviation;
}

TEST(InputRobustness, AByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(ParseProblem(bom + kProblem, "case.toml").vehicle.mass_kg, 1.6);
  // Not part of the first name, nor of the value's text.
  const std::string message = ProblemMessage(bom + "mas_kg = 1.50\n" + kProblem);
  EXPECT_NE(message.find("case.toml:1: mas_kg = 1.50: expected a section"), std::string::npos)
      << message;
  EXPECT_EQ(message.find(bom), std::string::npos);
  EXPECT_EQ(
      ParseProblem(kProblem + "[problem]\nname = \"" + bom + "x\"\n", "case.toml").problem.name,
      bom + "x");  // inside a string it is text
  // Through the CLI.
  const fs::path dir = FreshTempDir("input_bom");
  std::ofstream(dir / "bom.toml", std::ios::binary) << bom << kProblem;
  const CommandResult run =
      RunSixdof("run " + (dir / "bom.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(InputRobustness, ALongValueIsShortenedInTheMessage) {
  // An 8000-byte unknown header cell (a fuzzed measurement file) was echoed whole, twice.
  const std::string cell(8000, 'x');
  std::string message;
  try {
    ParseMeasurements("time_s,altitude_m," + cell + "\n0,1,2\n", "m.csv");
  } catch (const InputError& error) {
    message = error.what();
  }
  // The key path ("column 3 (xx...x)") and the value, each cut after 160 bytes.
  EXPECT_NE(message.find("m.csv:1: column 3 (" + cell.substr(0, 150) + "... (8011 bytes) = " +
                         cell.substr(0, 160) + "... (8000 bytes): expected"),
            std::string::npos)
      << message.substr(0, 600);
  EXPECT_LT(message.size(), 800u) << message.substr(0, 600);
  // Cut at a character boundary: 159 ASCII bytes then a two-byte degree sign.
  const std::string utf8 = std::string(159, 'a') + "\u00b0" + std::string(300, 'b');
  std::string cut;
  try {
    ParseMeasurements("time_s,altitude_m," + utf8 + "\n0,1,2\n", "m.csv");
  } catch (const InputError& error) {
    cut = error.what();
  }
  EXPECT_NE(cut.find(std::string(159, 'a') + "... (461 bytes)"), std::string::npos) << cut;
}

TEST(InputRobustness, ANulByteDoesNotCutTheMessageShort) {
  const std::string nul(1, '\0');
  const std::string message = ProblemMessage(kProblem + "[problem]\nname = \"a" + nul + "b\"\n");
  EXPECT_NE(message.find("case.toml:16: 'name = \"a\\u0000b\"': expected valid TOML"),
            std::string::npos)
      << message;
  const std::string set = ProblemMessage(kProblem, {"vehicle.mass_kg=1" + nul + "5"});
  EXPECT_NE(set.find("--set vehicle.mass_kg = 1\\u00005: expected a number (kg)"),
            std::string::npos)
      << set;
  // Through the CLI, which prints the message.
  const fs::path dir = FreshTempDir("input_nul");
  std::ofstream(dir / "nul.toml", std::ios::binary)
      << kProblem << "[problem]\nname = \"a" << nul << "b\"\n";
  const CommandResult run = RunSixdof("run " + (dir / "nul.toml").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("expected valid TOML"), std::string::npos) << run.output;
}

TEST(InputRobustness, ASetValueSpanningLinesIsAnError) {
  const std::string smuggled = "vehicle.mass_kg=1.6\n[vehicle]\nmass_kg=-1";
  const std::string message = ProblemMessage(kProblem, {smuggled});
  EXPECT_EQ(message,
            "--set vehicle.mass_kg = 1.6\\n[vehicle]\\nmass_kg=-1: expected a value on one line "
            "(one TOML value, or a bare string)");
  // Also for the base problem of an optimization, and through the CLI.
  const std::string optimize = What([&] {
    LoadOptimization(SourceDir() / "problems/optimize/finner_range/optimize.toml", {smuggled});
  });
  EXPECT_NE(optimize.find("--set vehicle.mass_kg = 1.6\\n[vehicle]"), std::string::npos)
      << optimize;
  const CommandResult run = RunSixdof("run problems/demo/finner_coast.toml --set '" + smuggled +
                                      "' --out " + FreshTempDir("input_set").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--set vehicle.mass_kg = 1.6\\n[vehicle]\\nmass_kg=-1: expected a "
                            "value on one line"),
            std::string::npos)
      << run.output;
}

TEST(InputRobustness, AFlightSetEntryOfAFitFileIsNamedWhereItIsWritten) {
  // It was reported as the command line's "--set vehicle.mass_kg".
  const fs::path dir = FreshTempDir("fit_flight_set");
  for (const char* name : {"coast.toml", "coast.csv", "fit.toml"}) {
    fs::copy_file(SourceDir() / "problems/fit/gps_coast" / name, dir / name);
  }
  std::string fit = ReadFile(dir / "fit.toml");
  const std::string anchor = "measurements = \"coast.csv\"\n";
  fit.insert(fit.find(anchor) + anchor.size(), "set = [\"vehicle.mass_kg=-1\"]\n");
  std::ofstream(dir / "fit.toml") << fit;
  const CommandResult run = RunSixdof("fit " + (dir / "fit.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("fit.toml:24: flight[1].set: vehicle.mass_kg = -1.0: expected > 0 (kg)"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("--set"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace sixdof::testing
