#pragma once
// The journal of a Monte Carlo run: every finished sample, one line each (sample_record.h),
// appended and flushed as the coordinator receives it, in the output folder
// (<out>/.sixdof-journal). A run that completes writes its files and removes the journal; a
// run that is killed leaves it, and `--resume` takes the samples it holds and runs only the
// others, so the finished samples are not changed (their metrics are stored bit for bit).
//
// The first line names the study: a fingerprint (FNV-1a, 64 bits) of its resolved file with
// the sample count left out, so a journal is only resumed by the same study (possibly with
// more samples), never by an edited one.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "sixdof/core/output_set.h"
#include "sixdof/montecarlo/montecarlo_spec.h"
#include "sixdof/montecarlo/sample_record.h"

namespace sixdof {


/// The fingerprint of a study (its resolved text, sample count left out).
std::string StudyFingerprint(const MonteCarloSpec& spec);

class SampleJournal {
 public:
  /// Opens `dir`/.sixdof-journal for `fingerprint`. With `resume`, the records of an
  /// existing journal of the same study are kept (records()) and appended to; a journal of
  /// another study is an InputError naming it. Without, any journal is started anew.
  SampleJournal(const std::filesystem::path& dir, const std::string& fingerprint,
                std::size_t metric_count, bool resume);

  /// The records of the resumed journal, by index (the last of a repeated index).
  const std::map<std::uint64_t, SampleRecord>& records() const { return records_; }

  /// Appends a record and flushes it.
  void Append(const SampleRecord& record);

  /// Removes the journal (after the result is written).
  void Remove();

 private:
  std::filesystem::path path_;
  std::map<std::uint64_t, SampleRecord> records_;
  std::ofstream out_;
};

}  // namespace sixdof
