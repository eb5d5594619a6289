#pragma once
// A progress bar with ETA on a terminal; silent when stdout is not one.

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace ovaldem::app {

class ProgressBar {
 public:
  explicit ProgressBar(bool wanted = true)
      : enabled_(wanted && isatty(STDOUT_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

  void update(const std::string& stage, double fraction) {
    if (!enabled_) return;
    if (stage != stage_) {
      stage_ = stage;
      start_ = std::chrono::steady_clock::now();
    }
    fraction = fraction < 0 ? 0 : fraction > 1 ? 1 : fraction;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::printf("\r  %-12s [%s%s] %5.1f%%  ETA %3d:%02d ", stage.c_str(), std::string(filled, '#').c_str(),
                std::string(kWidth - filled, '.').c_str(), 100.0 * fraction,
                static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    std::fflush(stdout);
  }

  void done() {
    if (!enabled_ || stage_.empty()) return;
    std::printf("\r%80s\r", "");
    std::fflush(stdout);
    stage_.clear();
  }

 private:
  bool enabled_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ovaldem::app
