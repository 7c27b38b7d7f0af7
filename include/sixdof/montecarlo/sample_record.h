#pragma once
// One Monte Carlo sample's outcome and its two encodings: the bytes a worker sends to the
// coordinator (exact: the doubles' bits), and a journal line (exact too: hexadecimal floating
// point), from which --resume takes the samples an interrupted run had finished.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sixdof/study/evaluator.h"

namespace sixdof {

struct SampleRecord {
  std::uint64_t index = 0;
  PointStatus status = PointStatus::kError;
  std::string message;          ///< why not ok
  std::vector<double> metrics;  ///< the study's metrics, in order (NaN when not computed)
  long steps = 0;               ///< accepted integration steps
  bool ok() const { return status == PointStatus::kOk; }
};

/// Bytes of a record (for the distributor) and back; std::nullopt for bytes not made by
/// EncodeRecord.
std::string EncodeRecord(const SampleRecord& record);
std::optional<SampleRecord> DecodeRecord(std::string_view bytes);

/// A journal line (no newline) and back; std::nullopt for a line that is not a complete
/// record with `metric_count` metrics (a line cut by a kill).
std::string JournalLine(const SampleRecord& record);
std::optional<SampleRecord> ParseJournalLine(std::string_view line, std::size_t metric_count);

/// The status names of samples.csv and statistics.json ("ok", "invalid_point", ...).
std::optional<PointStatus> PointStatusFromString(std::string_view name);

}  // namespace sixdof
