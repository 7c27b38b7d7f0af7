#include "sixdof/montecarlo/sample_journal.h"

#include <cstdio>

#include "sixdof/core/error.h"
#include "sixdof/montecarlo/montecarlo_schema.h"

namespace sixdof {
namespace {

constexpr const char* kHeader = "sixdof montecarlo journal v1 ";

std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

std::string StudyFingerprint(const MonteCarloSpec& spec) {
  MonteCarloSpec copy = spec;
  copy.samples = 0;  // more samples may be asked for on resuming
  copy.block = 0;    // and the work divided otherwise
  copy.source_file.clear();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(Fnv1a(FormatResolvedMonteCarlo(copy))));
  return hex;
}

SampleJournal::SampleJournal(const std::filesystem::path& dir, const std::string& fingerprint,
                             std::size_t metric_count, bool resume)
    : path_(dir / kOutputJournal) {
  const std::string header = kHeader + fingerprint;
  if (resume) {
    std::ifstream in(path_);
    std::string line;
    if (in && std::getline(in, line)) {
      if (line != header) {
        throw InputError(InputIssue{path_.string(), "--resume", 1, line,
                                    "the journal of this study (" + header +
                                        "): it was written by another study or version; run "
                                        "without --resume to start over"});
      }
      while (std::getline(in, line)) {
        if (in.eof()) break;  // the last line was cut by the kill: no newline
        if (auto record = ParseJournalLine(line, metric_count)) {
          records_[record->index] = std::move(*record);
        }
      }
    }
  }
  const bool append = resume && !records_.empty();
  bool cut = false;  // the file ends inside a line: the next record starts on a new one
  if (append) {
    std::ifstream in(path_, std::ios::binary | std::ios::ate);
    char last = '\n';
    if (in && in.tellg() > 0 && in.seekg(-1, std::ios::end).get(last)) cut = last != '\n';
  }
  out_.open(path_, append ? std::ios::app : std::ios::trunc);
  if (cut) out_ << '\n';
  if (!out_) throw std::runtime_error("cannot write the journal " + path_.string());
  if (!append) {
    out_ << header << '\n';
    out_.flush();
  }
}

void SampleJournal::Append(const SampleRecord& record) {
  out_ << JournalLine(record) << '\n';
  out_.flush();
}

void SampleJournal::Remove() {
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

}  // namespace sixdof
