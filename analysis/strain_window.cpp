// SPDX-License-Identifier: MIT
#include "analysis/strain_window.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace ovaldem::analysis {

namespace {
constexpr double kSlack = 0.01;  // of a window: states are saved at the first step past their strain
}

WindowStart window_start(const solver::Snapshot& s, std::string name) {
  return {std::move(name), s.step, s.gamma, s.top_x, s.ux, s.uy, s.rotation};
}

std::optional<std::size_t> choose_window_start(const std::vector<double>& earlier, double gamma, double window) {
  if (earlier.empty()) return std::nullopt;
  for (std::size_t k = earlier.size(); k-- > 0;)
    if (std::abs(gamma - earlier[k]) >= (1.0 - kSlack) * window) return k;
  return 0;  // the shear is younger than a window
}

solver::Snapshot incremental(const solver::Snapshot& now, const WindowStart& start, double window,
                             const std::string& now_name) {
  if (start.ux.size() != now.size())
    throw std::invalid_argument("the window's start state has " + std::to_string(start.ux.size()) +
                                " elements and its end " + std::to_string(now.size()));
  if (!now.has_reference)
    throw std::invalid_argument("an incremental field needs a sheared state (this one has no shear reference)");
  solver::Snapshot s = now;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.ux[i] -= start.ux[i];
    s.uy[i] -= start.uy[i];
    s.rotation[i] -= start.rotation[i];
  }
  s.window = solver::StrainWindow{window, start.step, start.gamma, now.top_x - start.top_x, start.name, now_name};
  return s;
}

WindowHistory::WindowHistory(double window) : window_(window) {
  if (!(window > 0.0 && window <= 10.0)) throw std::invalid_argument("the strain window must be in (0, 10]");
}

solver::Snapshot WindowHistory::next(const solver::Snapshot& s, const std::string& name) {
  std::vector<double> gammas;
  for (const WindowStart& w : starts_) gammas.push_back(w.gamma);
  const std::optional<std::size_t> k = choose_window_start(gammas, s.gamma, window_);
  // Before the shear (no reference) and at its first snapshot the window is
  // empty: the snapshot is its own start.
  const WindowStart self = window_start(s, name);
  solver::Snapshot out = s.has_reference ? incremental(s, k ? starts_[*k] : self, window_, name) : s;
  if (k) starts_.erase(starts_.begin(), starts_.begin() + static_cast<std::ptrdiff_t>(*k));
  if (s.has_reference) starts_.push_back(self);
  return out;
}

WindowedSink::WindowedSink(std::unique_ptr<solver::SnapshotSink> inner, double window)
    : inner_(std::move(inner)), history_(window) {}

void WindowedSink::consume(const solver::Snapshot& snapshot) {
  inner_->consume(history_.next(snapshot, "step " + std::to_string(snapshot.step)));
}

}  // namespace ovaldem::analysis
