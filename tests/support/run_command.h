#pragma once
// Running the sixdof binary from tests.

#include <filesystem>
#include <string>

namespace sixdof::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` through the shell (stderr merged into stdout).
CommandResult RunCommand(const std::string& command);

/// Runs the built CLI with the given arguments (already shell-quoted where needed), from the
/// repository root so that relative problem paths work.
CommandResult RunSixdof(const std::string& arguments);

/// A fresh, empty temporary directory unique to `tag` (removed first if it exists).
std::filesystem::path FreshTempDir(const std::string& tag);

/// Whole file as a string ("" if missing).
std::string ReadFile(const std::filesystem::path& path);

/// A JSON result without the lines that name the run rather than its inputs: "wall_time_s" and
/// the provenance's "command_line" (two runs into different folders differ only there).
std::string WithoutRunLines(const std::string& json);

}  // namespace sixdof::testing
