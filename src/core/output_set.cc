#include "sixdof/core/output_set.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sixdof {
namespace {

namespace fs = std::filesystem;

/// Writes `content` to a new file "<folder>/.<name>.XXXXXX" (mkstemp: unique, created
/// exclusively) and returns its path.
fs::path WriteTemporary(const fs::path& target, const std::string& content) {
  std::string pattern = (target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = mkstemp(pattern.data());
  if (fd < 0) {
    throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(errno));
  }
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int cause = errno;
      close(fd);
      unlink(pattern.c_str());
      throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(cause));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  fchmod(fd, 0644);
  if (close(fd) != 0) {
    unlink(pattern.c_str());
    throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(errno));
  }
  return pattern;
}

}  // namespace

void OutputSet::Add(const fs::path& relative, std::string content) {
  for (auto& [path, text] : files_) {
    if (path == relative) {
      text = std::move(content);
      return;
    }
  }
  files_.emplace_back(relative, std::move(content));
}

std::vector<fs::path> OutputSet::Commit() const {
  std::vector<fs::path> targets, temporaries;
  try {
    for (const auto& [relative, content] : files_) {
      const fs::path target = dir_ / relative;
      if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
      temporaries.push_back(WriteTemporary(target, content));
      targets.push_back(target);
    }
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
    throw;
  }
  for (std::size_t i = 0; i < targets.size(); ++i) fs::rename(temporaries[i], targets[i]);
  return targets;
}

}  // namespace sixdof
