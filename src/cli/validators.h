#pragma once
// CLI11 validators shared by the subcommands' flags.

#include <string>

#include <CLI/CLI.hpp>

namespace sixdof::cli {

/// A path flag that must not be empty (`--out ''` is an error, not the default folder).
inline CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](std::string& value) {
        return value.empty() ? std::string("a folder or file name, not an empty string") : std::string();
      },
      "NONEMPTY");
}

}  // namespace sixdof::cli
