#pragma once
// The files of one result, written as a set into an output folder that one process owns at a
// time.
//
// Files are collected first (nothing touches the disk while a command can still fail on its
// input). Commit() then
//   1. takes the folder's lock (flock on the folder itself; released when the process ends,
//      however it ends): a second sixdof process writing to the same folder is refused with
//      a clear message instead of interleaving its files with this one's;
//   2. checks ownership: a folder that exists, is not empty and holds no manifest (below) was
//      not written by sixdof, and is refused (nothing in it is overwritten or removed);
//   3. writes each file to a temporary file with a unique name (mkstemp) in its final folder
//      and, once every one is written, renames them all into place;
//   4. removes the files the folder's previous result owned and this one does not (a stale
//      resonance.csv, run_3/, flights/<old>/), then empty folders they leave, and writes the
//      manifest `.sixdof-outputs`: the relative paths of the files this result owns.
// A failure while writing removes the temporaries and leaves the previous result as it was.
// Files of other sixdof results inside the folder (plots/ of `sixdof plot`, with a manifest
// of their own) are not this result's and are left alone.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sixdof {

/// The output folder cannot be used (busy, or not sixdof's): the message says why and what
/// to do. The CLI exits with 2 (nothing was written).
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The name of the manifest of owned files in an output folder.
inline constexpr const char* kOutputManifest = ".sixdof-outputs";
/// The journal of a run in progress (montecarlo/sample_journal.h): a folder holding one is
/// sixdof's, like one with a manifest (an interrupted first run has no manifest yet).
inline constexpr const char* kOutputJournal = ".sixdof-journal";

class OutputSet {
 public:
  enum class Ownership {
    kFolder,  ///< the folder is the result's: steps 2 and 4 above
    kFiles,   ///< only the named files are (`sixdof measure --out FILE`): no manifest
  };

  explicit OutputSet(std::filesystem::path dir, Ownership ownership = Ownership::kFolder)
      : dir_(std::move(dir)), ownership_(ownership) {}
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

  /// Creates the folder if needed and takes its lock now, for the rest of this object's life
  /// (a command calls it once its input is valid, before the long part); Commit() takes it
  /// otherwise. Throws OutputFolderError when another process holds it or the folder is not
  /// sixdof's.
  void Lock();

  /// A file at dir/relative (sub-folders are created at Commit); a second Add of the same
  /// path replaces the first.
  void Add(const std::filesystem::path& relative, std::string content);

  /// Writes the set and releases the lock; returns the paths written, in the order added. Throws
  /// OutputFolderError for a busy or foreign folder (nothing written), std::runtime_error
  /// naming the path that could not be written.
  std::vector<std::filesystem::path> Commit();

  bool empty() const { return files_.empty(); }

 private:
  /// The files the previous result owned (its manifest), empty without one.
  std::vector<std::filesystem::path> PreviousFiles() const;
  void RemoveStale(const std::vector<std::filesystem::path>& previous) const;

  std::filesystem::path dir_;
  Ownership ownership_;
  std::vector<std::pair<std::filesystem::path, std::string>> files_;
  int lock_fd_ = -1;
};

}  // namespace sixdof
