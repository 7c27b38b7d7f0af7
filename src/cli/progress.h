#pragma once
// Progress of a long run on stderr: done / total, rate, ETA and failures. On a terminal one
// line updated in place (at most 10 times a second); otherwise (a log, CI) a line every
// `every_s` seconds, and a last one at the end.

#include <chrono>
#include <cstddef>
#include <string>

namespace sixdof::cli {

class ProgressLine {
 public:
  /// `what` names the run ("montecarlo"); `total` items; `quiet` prints nothing.
  ProgressLine(std::string what, std::size_t total, bool quiet, double every_s = 5.0);
  /// One more item done (failed: its status is not ok).
  void Tick(bool failed);
  /// The last line (and the end of the updating one).
  void Finish();

 private:
  void Print(bool final_line);

  std::string what_;
  std::size_t total_;
  bool quiet_;
  bool terminal_;
  double every_s_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace sixdof::cli
