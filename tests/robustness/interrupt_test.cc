// Issue #15 item 8: SIGINT / SIGTERM stop a command at its next safe point. An optimization
// or a fit keeps the best point so far (status "interrupted", its files written, exit 130 /
// 143); a run writes nothing and leaves no temporary file.
//
// Each command is given far more work than the time before the signal (an optimization of 40
// starts, ~40 s; a fit with a small step limit, ~20 s; a run in rolling axes of a 16000 rad/s
// bullet, ~2 s), so the signal arrives while it works.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/reference.h"
#include "support/run_command.h"

namespace sixdof::testing {
namespace {

namespace fs = std::filesystem;

bool HasTemporary(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 7 && name[0] == '.' && name != ".sixdof-outputs") return true;
  }
  return false;
}

/// Runs the CLI with `arguments` from the repository root and sends `signal` after `seconds`.
CommandResult RunAndSignal(const std::string& arguments, const char* signal, double seconds) {
  return RunCommand("cd '" + SourceDir().string() + "' && timeout --preserve-status -s " + signal + " " +
                    std::to_string(seconds) + " '" + CliPath().string() + "' " + arguments);
}

/// Runs the CLI with `arguments` (stdout discarded, stderr to `log`) from the repository root and
/// sends `signal` once `marker` appears in `log`: the command has then reached the state the test
/// needs however loaded the machine is (a fixed delay raced the start-up under load).
CommandResult RunAndSignalAt(const std::string& arguments, const fs::path& log, const std::string& marker,
                             const char* signal) {
  return RunCommand("cd '" + SourceDir().string() + "' && ('" + CliPath().string() + "' " + arguments + " 2>'" +
                    log.string() + "' >/dev/null & pid=$!; until grep -q '" + marker + "' '" + log.string() +
                    "' 2>/dev/null || ! kill -0 $pid 2>/dev/null; do sleep 0.05; done; kill -" + signal +
                    " $pid; wait $pid)");
}

TEST(Interrupt, AnOptimizationKeepsTheBestPointSoFar) {
  const fs::path dir = FreshTempDir("interrupt_optimize");
  const fs::path out = dir / "result", log = dir / "progress.log";
  // SIGINT once the second start has begun (its first iteration line): a best point exists then.
  const CommandResult r = RunAndSignalAt(
      "optimize problems/optimize/finner_resonance/optimize.toml --multistart 40 --verbose --out " + out.string(), log,
      "start 1 iter 1 ", "INT");
  EXPECT_EQ(r.exit_code, 130) << r.output;
  const std::string json = ReadFile(out / "optimization.json");
  EXPECT_NE(json.find("\"status\": \"interrupted\""), std::string::npos) << json.substr(0, 800);
  for (const char* file : {"optimum.toml", "trajectory.csv", "summary.json", "optimization.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_FALSE(HasTemporary(out));
}

TEST(Interrupt, AFitKeepsItsLastIterate) {
  const fs::path dir = FreshTempDir("interrupt_fit");
  const fs::path source = SourceDir() / "problems/fit/spark_range";
  for (const auto& e : fs::directory_iterator(source)) fs::copy_file(e.path(), dir / e.path().filename());
  // The shots with a step limit 20 times below their steps: the fit takes ~20 s.
  for (const char* shot : {"shot_1.toml", "shot_2.toml", "shot_3.toml"}) {
    std::string text = ReadFile(dir / shot);
    const std::string key = "[integrator]\n";
    ASSERT_NE(text.find(key), std::string::npos) << shot;
    text.insert(text.find(key) + key.size(), "max_step_s = 5e-5\n");
    std::ofstream(dir / shot) << text;
  }
  const fs::path out = dir / "result", log = dir / "progress.log";
  // SIGTERM once the first iteration is done: an iterate exists then.
  const CommandResult r =
      RunAndSignalAt("fit " + (dir / "fit.toml").string() + " --verbose --out " + out.string(), log, "iteration   1:", "TERM");
  EXPECT_EQ(r.exit_code, 143) << r.output;
  const std::string json = ReadFile(out / "fit.json");
  EXPECT_NE(json.find("\"termination\": \"INTERRUPTED\""), std::string::npos) << json.substr(0, 800);
  EXPECT_NE(json.find("\"estimate\""), std::string::npos);
  EXPECT_FALSE(HasTemporary(out));
}

TEST(Interrupt, ARunWritesNothing) {
  const fs::path out = FreshTempDir("interrupt_run") / "result";
  const CommandResult r = RunAndSignal(
      "run problems/spin_stabilized/sierra_308.toml --set dynamics.body_axes=rolling "
      "--set termination.time_s=8 --quiet --out " + out.string(),
      "TERM", 1.0);  // the handler is installed within ms; the run takes ~2.4 s (longer under load)
  EXPECT_EQ(r.exit_code, 143) << r.output;
  EXPECT_NE(r.output.find("nothing written"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  EXPECT_FALSE(HasTemporary(out));
}

}  // namespace
}  // namespace sixdof::testing
