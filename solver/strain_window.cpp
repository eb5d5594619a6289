// SPDX-License-Identifier: MIT
#include "solver/strain_window.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "solver/state_io.hpp"

namespace ovaldem {

namespace {
constexpr double kSlack = 0.01;  // of a window: states are saved at the first step past their strain
}

WindowStart window_start(const Snapshot& s, std::string name) {
  return {std::move(name), s.step, s.gamma, s.top_x, s.ux, s.uy, s.rotation};
}

std::optional<std::size_t> choose_window_start(const std::vector<double>& earlier, double gamma, double window) {
  if (earlier.empty()) return std::nullopt;
  for (std::size_t k = earlier.size(); k-- > 0;)
    if (std::abs(gamma - earlier[k]) >= (1.0 - kSlack) * window) return k;
  return 0;  // the shear is younger than a window
}

Snapshot incremental(const Snapshot& now, const WindowStart& start, double window, const std::string& now_name) {
  if (start.ux.size() != now.size())
    throw std::invalid_argument("the window's start state has " + std::to_string(start.ux.size()) +
                                " elements and its end " + std::to_string(now.size()));
  if (!now.has_reference)
    throw std::invalid_argument("an incremental field needs a sheared state (this one has no shear reference)");
  Snapshot s = now;
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.ux[i] -= start.ux[i];
    s.uy[i] -= start.uy[i];
    s.rotation[i] -= start.rotation[i];
  }
  s.window = StrainWindow{window, start.step, start.gamma, now.top_x - start.top_x, start.name, now_name};
  return s;
}

Snapshot incremental_of_state(const std::string& path, const Snapshot& now, double window) {
  namespace fs = std::filesystem;
  if (!now.has_reference) throw std::runtime_error(path + ": the state has no shear reference: no strain window");
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::vector<std::string> earlier;
  std::vector<double> gammas;
  for (const std::string& f : state_files(dir.string())) {
    if (fs::equivalent(f, path)) break;
    const SavedState s = load_state(f);
    if (!s.shear) continue;
    earlier.push_back(f);
    gammas.push_back(s.world.top().x / s.shear->height);  // as make_snapshot's gamma
  }
  const std::optional<std::size_t> k = choose_window_start(gammas, now.gamma, window);
  if (!k) throw std::runtime_error(path + ": no earlier sheared state beside it to start a strain window from");
  const SavedState start = load_state(earlier[*k]);
  const Snapshot s0 = make_snapshot(start.world, &*start.shear, "");
  try {
    return incremental(now, window_start(s0, fs::path(earlier[*k]).filename().string()), window,
                       fs::path(path).filename().string());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

WindowHistory::WindowHistory(double window) : window_(window) {
  if (!(window > 0.0 && window <= 10.0)) throw std::invalid_argument("the strain window must be in (0, 10]");
}

Snapshot WindowHistory::next(const Snapshot& s, const std::string& name) {
  std::vector<double> gammas;
  for (const WindowStart& w : starts_) gammas.push_back(w.gamma);
  const std::optional<std::size_t> k = choose_window_start(gammas, s.gamma, window_);
  // Before the shear (no reference) and at its first snapshot the window is
  // empty: the snapshot is its own start.
  const WindowStart self = window_start(s, name);
  Snapshot out = s.has_reference ? incremental(s, k ? starts_[*k] : self, window_, name) : s;
  if (k) starts_.erase(starts_.begin(), starts_.begin() + static_cast<std::ptrdiff_t>(*k));
  if (s.has_reference) starts_.push_back(self);
  return out;
}

WindowedSink::WindowedSink(std::unique_ptr<SnapshotSink> inner, double window)
    : inner_(std::move(inner)), history_(window) {}

void WindowedSink::consume(const Snapshot& snapshot) {
  inner_->consume(history_.next(snapshot, "step " + std::to_string(snapshot.step)));
}

}  // namespace ovaldem
