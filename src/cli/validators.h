#pragma once
// CLI11 validators shared by the subcommands' flags.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sixdof/input/input_file.h"

namespace sixdof::cli {

/// A path flag that must not be empty (`--out ''` is an error, not the default folder).
inline CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](std::string& value) {
        return value.empty() ? std::string("a folder or file name, not an empty string") : std::string();
      },
      "NONEMPTY");
}

/// --allow-outside-paths and --max-input-bytes (input/input_file.h) on a subcommand that reads
/// input files; the command applies them with ApplyInputPolicy before reading anything.
struct InputPolicyFlags {
  bool allow_outside_paths = false;
  std::uintmax_t max_input_bytes = InputPolicy{}.max_file_bytes;
  std::uintmax_t max_table_points = InputPolicy{}.max_table_points;
  std::uintmax_t max_samples = InputPolicy{}.max_samples;
  double max_run_time_s = InputPolicy{}.max_run_time_s;
};

/// --set key.path=value (repeatable) for a study file's base problem (optimize, montecarlo).
inline void AddBaseSetOption(CLI::App* command, std::vector<std::string>& entries) {
  command->add_option("--set", entries,
                      "Override a scalar of the base problem by its dotted path (repeatable)")
      ->take_last()
      ->allow_extra_args(false);
}

/// --quiet and --verbose of a command with progress (cli/progress.h).
inline void AddVerbosityFlags(CLI::App* command, bool& quiet, bool& verbose) {
  command->add_flag("--quiet", quiet, "Print nothing but errors");
  command->add_flag("--verbose", verbose,
                    "Progress on a line per step (default: one updating line on a terminal, a line "
                    "every 5 s otherwise)");
}

inline void AddInputPolicyFlags(CLI::App* command, InputPolicyFlags& flags) {
  command->add_flag("--allow-outside-paths", flags.allow_outside_paths,
                    "Let file references inside input files (tables, problems, measurements) "
                    "point outside the referring file's folder");
  command->add_option("--max-input-bytes", flags.max_input_bytes,
                      "Largest input file read (default 67108864: 64 MiB)")
      ->check(CLI::PositiveNumber);
  command->add_option("--max-table-points", flags.max_table_points,
                      "Most grid points of one coefficient table (default 10000000)")
      ->check(CLI::PositiveNumber);
  command->add_option("--max-samples", flags.max_samples,
                      "Most output samples a problem may ask for (default 2000000)")
      ->check(CLI::PositiveNumber);
  command->add_option("--max-run-time", flags.max_run_time_s,
                      "Wall time of one simulation in seconds before it stops with status "
                      "time_limit (default 3600)")
      ->check(CLI::PositiveNumber);
}

inline void ApplyInputPolicy(const InputPolicyFlags& flags) {
  SetInputPolicy({flags.allow_outside_paths, flags.max_input_bytes, flags.max_table_points,
                  flags.max_samples, flags.max_run_time_s});
}

}  // namespace sixdof::cli
