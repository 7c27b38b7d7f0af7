#include "sixdof/core/provenance.h"

#include <map>
#include <mutex>

#include "sixdof/core/sha256.h"

namespace sixdof {
namespace {

struct Registry {
  std::mutex mutex;
  std::string command_line;
  std::map<std::string, InputFileRecord> files;
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

/// An argument as the shell reads it back: bare when it has only safe characters, else in single
/// quotes (a quote itself as '\'').
std::string ShellQuoted(std::string_view arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                           "0123456789_-./=:,+@%") == std::string_view::npos;
  if (plain) return std::string(arg);
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void SetCommandLine(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i > 0 ? " " : "") + ShellQuoted(argv[i]);
  const std::lock_guard<std::mutex> lock(TheRegistry().mutex);
  TheRegistry().command_line = line;
}

std::string CommandLine() {
  const std::lock_guard<std::mutex> lock(TheRegistry().mutex);
  return TheRegistry().command_line;
}

void RecordInputFile(std::string path, std::string_view content) {
  InputFileRecord record{path, content.size(), Sha256Hex(content)};
  const std::lock_guard<std::mutex> lock(TheRegistry().mutex);
  TheRegistry().files[std::move(path)] = std::move(record);
}

std::vector<InputFileRecord> InputFilesRead() {
  const std::lock_guard<std::mutex> lock(TheRegistry().mutex);
  std::vector<InputFileRecord> out;
  for (const auto& [path, record] : TheRegistry().files) out.push_back(record);
  return out;
}

void ClearInputFiles() {
  const std::lock_guard<std::mutex> lock(TheRegistry().mutex);
  TheRegistry().files.clear();
}

void WriteProvenance(JsonWriter& j) {
  j.BeginObject("provenance").String("program", "sixdof").String("version", SIXDOF_VERSION);
  j.String("git", GitDescription()).String("command_line", CommandLine()).BeginArray("inputs");
  for (const InputFileRecord& f : InputFilesRead()) {
    j.BeginObject().String("path", f.path).Integer("bytes", static_cast<long long>(f.bytes));
    j.String("sha256", f.sha256).EndObject();
  }
  j.EndArray().EndObject();
}

}  // namespace sixdof
