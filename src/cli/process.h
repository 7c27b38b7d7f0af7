#pragma once
// Running an external program (gnuplot) without a shell: posix_spawnp with an argument vector,
// so that nothing in a name, a path or a file's content is ever interpreted as a command.

#include <string>
#include <vector>

namespace sixdof::cli {

/// Runs argv[0] (looked up in PATH) with the arguments argv[1...], its standard output and
/// standard error appended to *output, standard input from /dev/null. Returns its exit status,
/// or -1 when it could not be started or did not exit normally.
int RunProgram(const std::vector<std::string>& argv, std::string* output);

}  // namespace sixdof::cli
