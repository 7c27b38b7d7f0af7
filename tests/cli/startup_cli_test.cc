// Start-up guard (issue #16, item 1): `sixdof --version`, `sixdof run` and a Monte Carlo run on
// threads load none of the solver back ends (Ceres' solver, Ipopt, NLopt, MPI and the libraries
// behind them): the executable does not even name them, and sixdof_backends.so, which does, is
// loaded by the first fit, optimization or MPI-launched Monte Carlo run (src/cli/
// lazy_backends.cc). The dynamic loader lists every object it maps (LD_DEBUG=files); `sixdof
// fit` shows that the list catches the module when it is loaded. The atmosphere's part of the
// guard is tests/unit/environment/us1976_lazy_test.cc (nothing built before main).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

/// Libraries of the back ends (sonames' stems), and the module itself.
const std::vector<std::string> kBackendObjects = {
    "sixdof_backends.so", "libceres", "libglog", "libgflags", "libcholmod", "libspqr",
    "libipopt", "libdmumps", "libnlopt", "libmpi", "libopen-pal", "liblapack", "libblas",
    "libatlas", "libgfortran"};

/// The objects the dynamic loader mapped for `sixdof <arguments>` (its "file=" lines), and the
/// command's exit code.
CommandResult LoadedObjects(const std::string& arguments) {
  CommandResult r = RunCommand("cd '" + SourceDir().string() + "' && LD_DEBUG=files '" +
                               CliPath().string() + "' " + arguments);
  std::string files;
  std::size_t start = 0;
  while (start < r.output.size()) {
    std::size_t end = r.output.find('\n', start);
    if (end == std::string::npos) end = r.output.size();
    const std::string line = r.output.substr(start, end - start);
    if (line.find("file=") != std::string::npos) files += line + "\n";
    start = end + 1;
  }
  r.output = files;
  return r;
}

std::vector<std::string> BackendObjectsIn(const std::string& files) {
  std::vector<std::string> found;
  for (const std::string& name : kBackendObjects) {
    if (files.find(name) != std::string::npos) found.push_back(name);
  }
  return found;
}

TEST(StartupTest, VersionLoadsNoBackEnd) {
  const CommandResult r = LoadedObjects("--version");
  ASSERT_EQ(r.exit_code, 0);
  ASSERT_NE(r.output.find("libstdc++"), std::string::npos) << "no LD_DEBUG lines:\n" << r.output;
  EXPECT_EQ(BackendObjectsIn(r.output), std::vector<std::string>{}) << r.output;
}

TEST(StartupTest, RunLoadsNoBackEnd) {
  const auto out = FreshTempDir("startup_run");
  const CommandResult r =
      LoadedObjects("run problems/nesc/atmos_09.toml --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(BackendObjectsIn(r.output), std::vector<std::string>{}) << r.output;
}

TEST(StartupTest, MonteCarloOnThreadsLoadsNoBackEnd) {
  const auto out = FreshTempDir("startup_montecarlo");
  const CommandResult r = LoadedObjects(
      "montecarlo problems/montecarlo/demo_impact/montecarlo.toml --samples 2 --no-plots "
      "--quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(BackendObjectsIn(r.output), std::vector<std::string>{}) << r.output;
}

TEST(StartupTest, FitLoadsTheBackEndModule) {
  const auto out = FreshTempDir("startup_fit");
  const CommandResult r = LoadedObjects("fit problems/fit/spark_range/fit.toml --max-iterations 0 "
                                        "--quiet --out '" + out.string() + "'");
  ASSERT_NE(r.exit_code, -1);
  const std::vector<std::string> found = BackendObjectsIn(r.output);
  EXPECT_NE(std::find(found.begin(), found.end(), "sixdof_backends.so"), found.end()) << r.output;
  EXPECT_NE(std::find(found.begin(), found.end(), "libglog"), found.end()) << r.output;
}

}  // namespace
}  // namespace sixdof::testing
