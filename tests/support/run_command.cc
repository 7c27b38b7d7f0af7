#include "support/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/reference.h"

namespace sixdof::testing {

CommandResult RunCommand(const std::string& command) {
  CommandResult result;
  const std::string full = command + " 2>&1";
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

CommandResult RunSixdof(const std::string& arguments) {
  return RunCommand("cd '" + SourceDir().string() + "' && '" + CliPath().string() + "' " + arguments);
}

std::filesystem::path FreshTempDir(const std::string& tag) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("sixdof_test_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string WithoutRunLines(const std::string& json) {
  std::string out;
  std::size_t start = 0;
  while (start < json.size()) {
    std::size_t end = json.find('\n', start);
    end = end == std::string::npos ? json.size() : end + 1;
    const std::string_view line(json.data() + start, end - start);
    if (line.find("\"wall_time_s\"") == std::string_view::npos && line.find("\"command_line\"") == std::string_view::npos) {
      out.append(line);
    }
    start = end;
  }
  return out;
}

}  // namespace sixdof::testing
