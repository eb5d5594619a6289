// SPDX-License-Identifier: MIT
#pragma once
// What a run says beside its results: progress and notes, on stderr (the
// results go to stdout, so that `ovaldem ... > table.txt` holds only them).
// On a terminal progress is a bar redrawn in place; elsewhere (a Slurm log,
// `tee`, a file) a plain line every 5% or every minute, whichever comes
// first. `--quiet` silences both. A caller may take the progress instead
// (Python's progress bars): a sink given, every update goes to it.

#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <functional>
#include <string>

#include <unistd.h>

namespace ovaldem::run {

// --quiet: no progress and no notes (results and errors still print).
inline bool& quiet_console() {
  static bool quiet = false;
  return quiet;
}

// "ovaldem: note: ..." on stderr, unless --quiet.
[[gnu::format(printf, 1, 2)]] inline void note(const char* format, ...) {
  if (quiet_console()) return;
  std::fputs("ovaldem: note: ", stderr);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fputc('\n', stderr);
}

class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr double kLineStep = 0.05;     // a plain line every 5% ...
  static constexpr double kLineSeconds = 60.0;  // ... or every minute

  using Sink = std::function<void(const std::string& stage, double fraction)>;

  explicit ProgressBar(bool wanted = true, Sink sink = {})
      : enabled_(wanted && !quiet_console()),
        terminal_(isatty(STDERR_FILENO) == 1),
        start_(Clock::now()),
        sink_(std::move(sink)) {}

  void update(const std::string& stage, double fraction) {
    if (sink_) {
      sink_(stage, fraction);
      return;
    }
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (stage != stage_) {
      stage_ = stage;
      start_ = last_line_ = now;
      next_line_ = 0.0;
    }
    fraction = fraction < 0 ? 0 : fraction > 1 ? 1 : fraction;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int eta_s = static_cast<int>(eta);
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      std::fprintf(stderr, "\r  %-12s [%s%s] %5.1f%%  ETA %3d:%02d ", stage.c_str(), std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), 100.0 * fraction, eta_s / 60, eta_s % 60);
      return;
    }
    if (fraction < next_line_ && std::chrono::duration<double>(now - last_line_).count() < kLineSeconds) return;
    std::fprintf(stderr, "  %s %5.1f%%  %.0f s, ETA %d:%02d\n", stage.c_str(), 100.0 * fraction, elapsed, eta_s / 60,
                 eta_s % 60);
    last_line_ = now;
    next_line_ = (static_cast<int>(fraction / kLineStep) + 1) * kLineStep;
  }

  void done() {
    if (sink_ || !enabled_ || stage_.empty()) return;
    if (terminal_) std::fprintf(stderr, "\r%80s\r", "");
    stage_.clear();
  }

 private:
  bool enabled_, terminal_;
  std::string stage_;
  Clock::time_point start_, last_line_;
  double next_line_ = 0.0;
  Sink sink_;
};

}  // namespace ovaldem::run
