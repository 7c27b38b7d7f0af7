#pragma once
// The files of one result, written as a set. Files are collected first (nothing touches the
// disk while a command can still fail on its input), then Commit() writes each to a temporary
// file with a unique name in its final folder and, once every one is written, renames them
// all into place. A failure while writing removes the temporaries and leaves the folder's
// previous files as they were; two processes never share a temporary name.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sixdof {

class OutputSet {
 public:
  explicit OutputSet(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }

  /// A file at dir/relative (sub-folders are created at Commit); a second Add of the same
  /// path replaces the first.
  void Add(const std::filesystem::path& relative, std::string content);

  /// Writes the set; returns the paths written, in the order added. Throws
  /// std::runtime_error naming the path that could not be written.
  std::vector<std::filesystem::path> Commit() const;

  bool empty() const { return files_.empty(); }

 private:
  std::filesystem::path dir_;
  std::vector<std::pair<std::filesystem::path, std::string>> files_;
};

}  // namespace sixdof
