#include "support/reference.h"

#include <cstdlib>

namespace sixdof::testing {

bool Required(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && std::string(value) == "1";
}

bool GnuplotAvailable() {
  static const bool available = std::system("gnuplot --version > /dev/null 2>&1") == 0;
  return available;
}

std::filesystem::path ReferenceDir() {
  if (const char* env = std::getenv("SIXDOF_REFERENCE_DIR"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env);
  }
  return std::filesystem::path(SIXDOF_DEFAULT_REFERENCE_DIR);
}

std::filesystem::path FindReference(const std::string& relative) {
  const std::filesystem::path path = ReferenceDir() / relative;
  return std::filesystem::exists(path) ? path : std::filesystem::path();
}

std::filesystem::path SourceDir() { return std::filesystem::path(SIXDOF_SOURCE_DIR); }
std::filesystem::path CliPath() { return std::filesystem::path(SIXDOF_CLI_PATH); }

}  // namespace sixdof::testing
