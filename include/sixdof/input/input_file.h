#pragma once
// Reading input files: the one function that reads an input file's text (problem,
// optimization and fit files, CSV and MEMTAB tables, measurements, card decks), with the
// limits of the input policy and one message format for files that cannot be read; and the
// one rule for file references inside input files.
//
// Input files are data that people exchange: a reference inside one (a table's `file`, an
// optimization's `problem`, a fit flight's `problem` and `measurements`) resolves against the
// referring file's folder and must stay inside that folder's tree (after resolving `..` and
// symbolic links) unless the user allows otherwise (`--allow-outside-paths`). A file is read
// only when it is a regular file no larger than the policy's limit, so a device (/dev/zero),
// a FIFO or a huge file is an error, not a hang or an exhausted memory.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace sixdof {

/// What input may ask for (README "Reliability", "Limits"); the CLI's flags override each.
struct InputPolicy {
  bool allow_outside_paths = false;          ///< references may leave the referring folder
  std::uintmax_t max_file_bytes = 64u << 20; ///< larger input files are refused (64 MiB)
  std::uintmax_t max_table_points = 10'000'000;  ///< grid points of one table (80 MB of values)
  std::uintmax_t max_samples = 2'000'000;    ///< output samples a problem may ask for
  double max_run_time_s = 3600.0;            ///< wall time of one simulation (status time_limit)
};

/// The policy in force (process-wide; the CLI sets it from its flags before reading).
InputPolicy CurrentInputPolicy();
void SetInputPolicy(const InputPolicy& policy);

/// The whole file as bytes. Throws InputError naming the file: "expected an existing
/// <what>", "a readable <what> (reason)", "a <what>, not a directory", "a regular file",
/// "a <what> of at most N bytes".
std::string ReadInputFile(const std::filesystem::path& file, std::string_view what);

/// A reference `reference` written in `referring_file`, resolved against its folder.
struct ResolvedReference {
  std::filesystem::path path;     ///< the file to read
  std::optional<std::string> refused;  ///< what was expected, when the policy refuses it
};
ResolvedReference ResolveInputReference(const std::filesystem::path& referring_file,
                                        const std::string& reference);

}  // namespace sixdof
