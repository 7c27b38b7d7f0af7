#pragma once
// `sixdof run PROBLEM.toml [--out DIR] [--set key.path=value]... [--columns a,b,...]
// [--resonance] [--quiet | --verbose]`; a run that lasts over a second shows its progress
// (simulated time, steps) on stderr

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/validators.h"

namespace sixdof::cli {

struct RunCommandOptions {
  InputPolicyFlags input;  ///< --allow-outside-paths, --max-input-bytes
  std::string problem_file;
  std::string out_dir;  ///< default results/<problem file stem>/
  std::vector<std::string> set_overrides;
  std::vector<std::string> columns;  ///< trajectory.csv columns to write; empty: all
  bool resonance = false;  ///< also resonance.csv + summary "resonance" ([analysis] resonance)
  bool quiet = false;
  bool verbose = false;  ///< a progress line every second of a long run (cli/progress.h)
};

void SetUpRunCommand(CLI::App& app, RunCommandOptions& options);
int RunRunCommand(const RunCommandOptions& options);

}  // namespace sixdof::cli
