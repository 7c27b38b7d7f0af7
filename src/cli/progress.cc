#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace sixdof::cli {

StatusLine::StatusLine(Verbosity verbosity, double every_s)
    : verbosity_(verbosity), terminal_(isatty(STDERR_FILENO) == 1), every_s_(every_s) {}

void StatusLine::Update(std::string line) {
  if (verbosity_ == Verbosity::kQuiet) return;
  line_ = std::move(line);
  printed_ = false;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (verbosity_ == Verbosity::kVerbose || !any_ || since >= (terminal_ ? 0.1 : every_s_)) Print();
}

void StatusLine::Message(const std::string& line) {
  if (verbosity_ == Verbosity::kQuiet) return;
  if (drawn_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", line.c_str());
  if (drawn_) std::fprintf(stderr, "%s", line_.c_str());
  std::fflush(stderr);
}

void StatusLine::Finish() {
  if (verbosity_ == Verbosity::kQuiet) return;
  if (!printed_) Print();
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
  std::fflush(stderr);
}

void StatusLine::Print() {
  last_print_ = std::chrono::steady_clock::now();
  any_ = printed_ = true;
  if (terminal_ && verbosity_ == Verbosity::kNormal) {
    std::fprintf(stderr, "\r%s\033[K", line_.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line_.c_str());
  }
  std::fflush(stderr);
}

ProgressLine::ProgressLine(std::string what, std::size_t total, Verbosity verbosity, std::string unit,
                           double every_s)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      status_(verbosity, every_s),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::Tick(bool failed) {
  ++done_;
  if (failed) ++failed_;
  status_.Update(Format(false));
}

void ProgressLine::Finish() {
  if (done_ > 0) status_.Update(Format(true));
  status_.Finish();
}

std::string ProgressLine::Format(bool final_line) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %zu/%zu %s (%.1f %%), %.1f/s, %s %.0f s, %zu failed", what_.c_str(),
                done_, total_, unit_.c_str(), total_ > 0 ? 100.0 * done_ / total_ : 100.0, rate,
                final_line ? "took" : "ETA", final_line ? elapsed : eta, failed_);
  return line;
}

}  // namespace sixdof::cli
