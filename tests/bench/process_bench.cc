// Whole-process times of the CLI (issue #16: start-up included): `sixdof --version` and
// `sixdof run problems/nesc/atmos_09.toml` (with its output files), each a child process
// started with posix_spawn and waited for.
// Run: build/tests/sixdof_bench --benchmark_filter=process --benchmark_repetitions=10
//      (README "Performance" quotes the minimum).

#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/reference.h"
#include "support/run_command.h"

extern char** environ;

namespace sixdof {
namespace {

int Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", 1, 0);  // O_WRONLY
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void BM_Process(benchmark::State& state, std::vector<std::string> args) {
  args.insert(args.begin(), SIXDOF_CLI_PATH);
  for (auto _ : state) {
    if (Spawn(args) != 0) state.SkipWithError("the command failed");
  }
}

const std::string kOut = testing::FreshTempDir("process_bench").string();
BENCHMARK_CAPTURE(BM_Process, version, std::vector<std::string>{"--version"})
    ->Name("process/version")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Process, run_nesc09,
                  std::vector<std::string>{"run", testing::SourceDir() / "problems/nesc/atmos_09.toml",
                                           "--out", kOut, "--quiet"})
    ->Name("process/run_nesc09")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sixdof
