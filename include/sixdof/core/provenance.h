#pragma once
// The provenance of a result (issue #14 item 3): the program's version and the `git describe` of
// its build, the command line, and the SHA-256 of every input file read (problem, tables, decks,
// measurements, the files a study names), written as the "provenance" object of every JSON result
// (summary.json, optimization.json, fit.json, statistics.json). Input files are recorded by
// ReadInputFile (input/input_file.h), the single reader of input files; the record is the
// process's (thread-safe), so a program that runs several studies sees the files of all of them
// unless it calls ClearInputFiles() in between.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/core/json_writer.h"

namespace sixdof {

/// `git describe --always --dirty` of the source tree the library was built from ("unknown"
/// outside a git checkout), refreshed at every build.
const char* GitDescription();

/// The command line as one shell-quoted string (set by the CLI's main; "" in a library).
void SetCommandLine(int argc, const char* const* argv);
std::string CommandLine();

struct InputFileRecord {
  std::string path;  ///< as the program named it (relative to the working directory, or absolute)
  std::uintmax_t bytes = 0;
  std::string sha256;
};

/// Records one input file's content (ReadInputFile calls it); a path read again replaces its
/// record.
void RecordInputFile(std::string path, std::string_view content);
/// The files recorded so far, sorted by path.
std::vector<InputFileRecord> InputFilesRead();
void ClearInputFiles();

/// "provenance": {program, version, git, command_line, inputs: [{path, bytes, sha256}]}.
void WriteProvenance(JsonWriter& j);

}  // namespace sixdof
