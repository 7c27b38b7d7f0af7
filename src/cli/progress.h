#pragma once
// Progress of a long command on stderr.
//
// StatusLine: a status that changes (an optimizer's iterate, a fit's cost, runs done). On a
// terminal one line updated in place (at most 10 times a second); otherwise (a log, CI) the
// first update, then one every `every_s` seconds, and the last at the end; verbose: every
// update on a line of its own. Messages (warnings) go on lines of their own in every mode.
//
// ProgressLine: done / total items, rate, ETA and failures, on a StatusLine.

#include <chrono>
#include <cstddef>
#include <string>

namespace sixdof::cli {

enum class Verbosity { kQuiet, kNormal, kVerbose };

/// --quiet and --verbose as one value (quiet wins).
inline Verbosity VerbosityOf(bool quiet, bool verbose) {
  return quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal;
}

class StatusLine {
 public:
  explicit StatusLine(Verbosity verbosity, double every_s = 5.0);
  ~StatusLine() { Finish(); }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

  /// The status now.
  void Update(std::string line);
  /// A line of its own (a warning): the status line is cleared first and redrawn after.
  void Message(const std::string& line);
  /// Prints the last update if it has not been, and ends the terminal line. Idempotent.
  void Finish();

 private:
  void Print();

  Verbosity verbosity_;
  bool terminal_;
  double every_s_;
  std::string line_;
  bool printed_ = true;   ///< line_ is on screen (or in the log)
  bool drawn_ = false;    ///< a terminal line is open (no newline yet)
  bool any_ = false;      ///< an update was printed
  std::chrono::steady_clock::time_point last_print_;
};

class ProgressLine {
 public:
  /// `what` names the command ("montecarlo"); `total` items called `unit` ("samples").
  ProgressLine(std::string what, std::size_t total, Verbosity verbosity, std::string unit = "samples",
               double every_s = 5.0);
  /// One more item done (failed: its status is not ok).
  void Tick(bool failed);
  /// The last line (and the end of the updating one).
  void Finish();

 private:
  std::string Format(bool final_line) const;

  std::string what_, unit_;
  std::size_t total_;
  StatusLine status_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sixdof::cli
