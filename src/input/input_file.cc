#include "sixdof/input/input_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>

#include "sixdof/core/error.h"
#include "sixdof/core/provenance.h"

namespace sixdof {
namespace {

namespace fs = std::filesystem;

std::mutex g_policy_mutex;
InputPolicy g_policy;

/// Whether `path` lies in the folder tree of `folder` (both made absolute, `..` and symbolic
/// links resolved as far as they exist).
bool Inside(const fs::path& path, const fs::path& folder) {
  // The error_code forms: the throwing fs::absolute escaped the loaders (optimization_fuzz).
  std::error_code error;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, error), error);
  const fs::path f = fs::weakly_canonical(fs::absolute(folder, error), error);
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace

InputPolicy CurrentInputPolicy() {
  std::lock_guard<std::mutex> lock(g_policy_mutex);
  return g_policy;
}

void SetInputPolicy(const InputPolicy& policy) {
  std::lock_guard<std::mutex> lock(g_policy_mutex);
  g_policy = policy;
}

std::string ReadInputFile(const fs::path& file, std::string_view what) {
  std::error_code error;
  const std::string name(what);
  if (fs::is_directory(file, error)) {
    throw InputError(InputIssue{file.string(), "", 0, "", "a " + name + ", not a directory"});
  }
  if (fs::exists(file, error) && !fs::is_regular_file(file, error)) {
    throw InputError(InputIssue{file.string(), "", 0, "",
                                "a " + name + " that is a regular file (not a device, FIFO or "
                                "socket)"});
  }
  const std::uintmax_t limit = CurrentInputPolicy().max_file_bytes;
  const std::uintmax_t size = fs::file_size(file, error);
  if (!error && size > limit) {
    throw InputError(InputIssue{file.string(), "", 0, std::to_string(size) + " bytes",
                                "a " + name + " of at most " + std::to_string(limit) +
                                    " bytes (--max-input-bytes raises the limit)"});
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int cause = errno;
    throw InputError(InputIssue{file.string(), "", 0, "",
                                fs::exists(file, error)
                                    ? "a readable " + name + " (" + std::strerror(cause) + ")"
                                    : "an existing " + name});
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (text.size() > limit) {  // grew while being read
    throw InputError(InputIssue{file.string(), "", 0, "", "a " + name + " of at most " +
                                                              std::to_string(limit) + " bytes"});
  }
  RecordInputFile(file.lexically_normal().string(), text);  // the results' provenance
  return text;
}

ResolvedReference ResolveInputReference(const fs::path& referring_file, const std::string& reference) {
  const fs::path folder = referring_file.parent_path();
  ResolvedReference r;
  if (reference.empty()) {  // also what a key of the wrong type leaves (its issue is recorded)
    r.refused = "a file name (not empty)";
    return r;
  }
  fs::path path(reference);
  r.path = (path.is_relative() ? folder / path : path).lexically_normal();
  if (!CurrentInputPolicy().allow_outside_paths && !Inside(r.path, folder.empty() ? "." : folder)) {
    r.refused = "a file inside " + (folder.empty() ? std::string(".") : folder.string()) +
                " (the folder of " + referring_file.filename().string() +
                "); input files do not read outside their folder unless the command is given "
                "--allow-outside-paths";
  }
  return r;
}

}  // namespace sixdof
