// Issue #15 items 3 (a time loop that never ends), 4 (unbounded sample counts) and 10 (flags
// silently accepted or misleading): each is refused with exit 2, a message naming the flag and
// what was expected, and nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

void ExpectRefused(const std::string& arguments, const std::string& message) {
  const CommandResult r = RunSixdof(arguments);
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << arguments << "\n" << r.output;
}

TEST(CliFlags, OutOfRangeValuesAreRefused) {
  const fs::path out = FreshTempDir("cli_flags") / "never";
  ExpectRefused("optimize problems/optimize/finner_resonance/optimize.toml --multistart -3 --out " + out.string(),
                "--multistart: Value -3 not in range 1");
  ExpectRefused("optimize problems/optimize/finner_resonance/optimize.toml --seed -1 --out " + out.string(),
                "--seed");
  ExpectRefused("optimize problems/optimize/finner_resonance/optimize.toml --check-gradient --fd-step 0",
                "--fd-step");
  ExpectRefused("fit problems/fit/gps_coast/fit.toml --threads 0 --out " + out.string(),
                "--threads: Value 0 not in range 1");
  ExpectRefused("fit problems/fit/gps_coast/fit.toml --max-iterations -5 --out " + out.string(),
                "--max-iterations");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliFlags, AnEmptyOutIsAnErrorNotTheDefaultFolder) {
  for (const char* command : {"run problems/demo/finner_coast.toml", "deck problems/legacy/finner_memtab.dat",
                              "fit problems/fit/gps_coast/fit.toml"}) {
    ExpectRefused(std::string(command) + " --out ''", "--out: a folder or file name, not an empty string");
  }
  EXPECT_FALSE(fs::exists(fs::path(SIXDOF_SOURCE_DIR) / "results" / "finner_coast"));
}

TEST(CliFlags, AnUnknownSubcommandIsNamedWithASuggestion) {
  ExpectRefused("simulate problems/demo/finner_coast.toml", "unknown subcommand 'simulate': expected one of run");
  ExpectRefused("optmize x.toml", "did you mean optimize?");
  // A subcommand's own subcommands too (CLI11 said "A subcommand is required").
  ExpectRefused("export kmz results/x", "sixdof export: unknown subcommand 'kmz': expected one of kml; did you mean kml?");
}

TEST(CliFlags, ASampleSpacingBelowTheTimeResolutionIsRefused) {
  const fs::path out = FreshTempDir("cli_flags_measure") / "m.csv";
  ExpectRefused("measure problems/demo/finner_coast.toml --columns altitude_m --sigma 1 --every 1e-300 "
                "--seed 1 --out " + out.string(),
                "--every = 1e-300: expected a sample spacing giving at most 2000000 samples");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace sixdof::testing
