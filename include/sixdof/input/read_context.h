#pragma once
// The state of one read: the issues found so far, where every value came from (line and
// text as written, for messages and cross-field checks), and scratch objects of the
// readers' hooks. ReadScope is one table of it: the display prefix of its paths
// ("base.", "variables[2].") and its line.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/core/error.h"

namespace sixdof {

/// How an issue of a `--set key.path=value` entry names its key: "--set key.path" as
/// InputIssue::key_path, with no file and no line.
inline constexpr std::string_view kSetIssuePrefix = "--set ";

/// Where a value came from.
struct Origin {
  int line = 0;      ///< 1-based line in the file; 0: set on the command line (--set)
  std::string text;  ///< the value as written
};

class ReadContext {
 public:
  explicit ReadContext(std::string file) : file_(std::move(file)) {}

  /// The file being read, as the user named it (messages; relative paths).
  const std::string& file() const { return file_; }

  void AddIssue(InputIssue issue) { issues_.push_back(std::move(issue)); }
  std::vector<InputIssue>& issues() { return issues_; }
  const std::vector<InputIssue>& issues() const { return issues_; }

  /// Records where the value at a display path ("base.vehicle.mass_kg") came from.
  void Record(const std::string& path, Origin origin) { origins_[path] = std::move(origin); }
  /// The origin of a display path; nullptr when it was not given.
  const Origin* Find(std::string_view path) const;
  /// Every recorded origin, by display path.
  const std::map<std::string, Origin, std::less<>>& origins() const { return origins_; }

  /// A scratch object of a hook, created on first use (e.g. a table section's raw keys).
  template <class T>
  T& Scratch(const std::string& key) {
    std::shared_ptr<void>& slot = scratch_[key];
    if (!slot) slot = std::make_shared<T>();
    return *static_cast<T*>(slot.get());
  }

  /// The loader's own data for its hooks (a base folder, --set entries); may be null.
  const void* loader = nullptr;

 private:
  std::string file_;
  std::vector<InputIssue> issues_;
  std::map<std::string, Origin, std::less<>> origins_;
  std::map<std::string, std::shared_ptr<void>> scratch_;
};

/// One table being read: relative paths of its schema become display paths with `prefix`.
class ReadScope {
 public:
  ReadScope(ReadContext& context, std::string prefix, int line)
      : context_(context), prefix_(std::move(prefix)), line_(line) {}

  ReadContext& context() { return context_; }
  const ReadContext& context() const { return context_; }
  const std::string& prefix() const { return prefix_; }
  int line() const { return line_; }  ///< of the table (0: unknown)

  /// The display path of a relative one ("" names the table itself).
  std::string Path(std::string_view relative) const;
  /// Whether a key below this table was given (in the file or with --set).
  bool Given(std::string_view relative) const { return Find(relative) != nullptr; }
  const Origin* Find(std::string_view relative) const { return context_.Find(Path(relative)); }
  /// The key's line when given, else the table's.
  int LineOf(std::string_view relative) const;

  /// An issue at a relative path, located where the value came from: its line and text as
  /// written when given (a --set value: "--set path", no file), else the table's line.
  /// `value` replaces the text as written when given.
  void Issue(std::string_view relative, std::string expected,
             std::optional<std::string> value = std::nullopt);
  /// An issue at an explicit line and value.
  void IssueAt(int line, std::string_view relative, std::string value, std::string expected);

 private:
  ReadContext& context_;
  std::string prefix_;
  int line_ = 0;
};

/// The scope of item `index` (0-based) of an array of tables ("variables[2]."), at the
/// item's line as recorded while reading.
ReadScope ItemScope(ReadContext& context, std::string_view array, std::size_t index);

/// Throws the context's issues as one InputError, if there are any: those located in the file
/// in line order, then the others (--set, flags, other files) in the order they were found.
void ThrowIfIssues(ReadContext& context);

}  // namespace sixdof
