#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace sixdof::cli {

ProgressLine::ProgressLine(std::string what, std::size_t total, bool quiet, double every_s)
    : what_(std::move(what)),
      total_(total),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) == 1),
      every_s_(every_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressLine::Tick(bool failed) {
  ++done_;
  if (failed) ++failed_;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (terminal_ ? 0.1 : every_s_)) Print(false);
}

void ProgressLine::Finish() {
  if (!quiet_ && done_ > 0) Print(true);
}

void ProgressLine::Print(bool final_line) {
  last_print_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_print_ - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %zu/%zu samples (%.1f %%), %.1f/s, %s %.0f s, %zu failed",
                what_.c_str(), done_, total_, total_ > 0 ? 100.0 * done_ / total_ : 100.0, rate,
                final_line ? "took" : "ETA", final_line ? elapsed : eta, failed_);
  if (terminal_) {
    std::fprintf(stderr, "\r%s\033[K%s", line, final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace sixdof::cli
