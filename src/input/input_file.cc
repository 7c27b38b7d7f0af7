#include "sixdof/input/input_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "sixdof/core/error.h"

namespace sixdof {

std::string ReadInputFile(const std::filesystem::path& file, std::string_view what) {
  std::error_code error;
  const std::string name(what);
  if (std::filesystem::is_directory(file, error)) {
    throw InputError(InputIssue{file.string(), "", 0, "", "a " + name + ", not a directory"});
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int cause = errno;
    throw InputError(InputIssue{file.string(), "", 0, "",
                                std::filesystem::exists(file, error)
                                    ? "a readable " + name + " (" + std::strerror(cause) + ")"
                                    : "an existing " + name});
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace sixdof
