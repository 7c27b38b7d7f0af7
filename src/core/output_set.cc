#include "sixdof/core/output_set.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

namespace sixdof {
namespace {

namespace fs = std::filesystem;

/// Writes `content` to a new file "<folder>/.<name>.XXXXXX" (mkstemp: unique, created
/// exclusively) and returns its path.
fs::path WriteTemporary(const fs::path& target, const std::string& content) {
  std::string name(1, '.');  // (not "." + ...: GCC 12 warns falsely, -Wrestrict)
  name.append(target.filename().string()).append(".XXXXXX");
  std::string pattern = (target.parent_path() / name).string();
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

OutputSet::~OutputSet() {
  if (lock_fd_ >= 0) close(lock_fd_);
}

void OutputSet::Add(const fs::path& relative, std::string content) {
  for (auto& [path, text] : files_) {
    if (path == relative) {
      text = std::move(content);
      return;
    }
  }
  files_.emplace_back(relative, std::move(content));
}

void OutputSet::Lock() {
  if (lock_fd_ >= 0) return;
  const fs::path dir = dir_.empty() ? fs::path(".") : dir_;
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw OutputFolderError(dir.string() + ": the output folder is a file; choose a folder with --out");
  }
  fs::create_directories(dir);
  lock_fd_ = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) {
    throw std::runtime_error("cannot open the output folder " + dir.string() + ": " + std::strerror(errno));
  }
  if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    close(lock_fd_);
    lock_fd_ = -1;
    throw OutputFolderError(dir.string() + ": another sixdof process is writing to this output "
                            "folder; wait for it to finish or choose another folder with --out");
  }
  // Ownership, under the lock (another writer's temporaries are never seen half-done).
  if (ownership_ == Ownership::kFolder && !fs::exists(dir / kOutputManifest, error) &&
      !fs::exists(dir / kOutputJournal, error) && !fs::is_empty(dir, error)) {
    close(lock_fd_);
    lock_fd_ = -1;
    throw OutputFolderError(dir.string() +
                            ": the output folder is not empty and holds no sixdof result (no " +
                            kOutputManifest + "); nothing was written. Choose a new or empty "
                            "folder with --out");
  }
}

std::vector<fs::path> OutputSet::PreviousFiles() const {
  std::vector<fs::path> files;
  std::ifstream in(dir_ / kOutputManifest);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const fs::path p = fs::path(line).lexically_normal();
    // Only plain relative paths inside the folder: the manifest is data like any other input.
    if (p.is_relative() && !p.empty() && *p.begin() != "..") files.push_back(p);
  }
  return files;
}

void OutputSet::RemoveStale(const std::vector<fs::path>& previous) const {
  std::set<fs::path> now;
  for (const auto& [relative, content] : files_) now.insert(relative.lexically_normal());
  std::error_code ignored;
  for (const fs::path& old : previous) {
    if (now.contains(old)) continue;
    fs::remove(dir_ / old, ignored);
    // Folders the stale file leaves empty (run_3/, flights/<old>/), up to the result folder.
    for (fs::path folder = old.parent_path(); !folder.empty(); folder = folder.parent_path()) {
      if (!fs::is_empty(dir_ / folder, ignored) || !fs::remove(dir_ / folder, ignored)) break;
    }
  }
}

std::vector<fs::path> OutputSet::Commit() {
  Lock();
  const std::vector<fs::path> previous =
      ownership_ == Ownership::kFolder ? PreviousFiles() : std::vector<fs::path>{};
  // The files by reference (a copy of trajectory.csv's text cost a tenth of a short run's
  // time in page faults), then the manifest.
  std::vector<std::pair<fs::path, const std::string*>> files;
  for (const auto& [relative, content] : files_) files.emplace_back(relative, &content);
  std::string manifest = "# files of the sixdof result in this folder (replaced by the next)\n";
  if (ownership_ == Ownership::kFolder) {
    for (const auto& [relative, content] : files_) manifest += relative.generic_string() + "\n";
    files.emplace_back(kOutputManifest, &manifest);
  }
  std::vector<fs::path> targets, temporaries;
  try {
    for (const auto& [relative, content] : files) {
      const fs::path target = dir_ / relative;
      if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
      temporaries.push_back(WriteTemporary(target, *content));
      targets.push_back(target);
    }
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& t : temporaries) fs::remove(t, ignored);
    throw;
  }
  for (std::size_t i = 0; i < targets.size(); ++i) fs::rename(temporaries[i], targets[i]);
  RemoveStale(previous);
  close(lock_fd_);  // the result is complete: the folder is free again
  lock_fd_ = -1;
  if (ownership_ == Ownership::kFolder) targets.pop_back();  // the manifest
  return targets;
}

}  // namespace sixdof
