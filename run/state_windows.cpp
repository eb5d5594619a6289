// SPDX-License-Identifier: MIT
#include "run/state_windows.hpp"

#include <filesystem>
#include <stdexcept>

#include "analysis/strain_window.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

solver::Snapshot incremental_of_state(const std::string& path, const solver::Snapshot& now, double window) {
  namespace fs = std::filesystem;
  if (!now.has_reference) throw std::runtime_error(path + ": the state has no shear reference: no strain window");
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::vector<std::string> earlier;
  std::vector<double> gammas;
  for (const std::string& f : solver::state_files(dir.string())) {
    if (fs::equivalent(f, path)) break;
    const solver::SavedState s = solver::load_state(f);
    if (!s.shear) continue;
    earlier.push_back(f);
    gammas.push_back(s.world.top().x / s.shear->height);  // as make_snapshot's gamma
  }
  const std::optional<std::size_t> k = analysis::choose_window_start(gammas, now.gamma, window);
  if (!k) throw std::runtime_error(path + ": no earlier sheared state beside it to start a strain window from");
  const solver::SavedState start = solver::load_state(earlier[*k]);
  const solver::Snapshot s0 = solver::make_snapshot(start.world, &*start.shear, "");
  try {
    return analysis::incremental(now, analysis::window_start(s0, fs::path(earlier[*k]).filename().string()), window,
                                 fs::path(path).filename().string());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::optional<analysis::ActiveBand> active_band_of_states(const std::vector<std::string>& files,
                                                          const analysis::ActiveBandRange& range,
                                                          double bin_diameters) {
  analysis::WindowHistory history(range.window);
  analysis::ActiveBandMeter meter(range, bin_diameters);
  for (const std::string& f : files) {
    const solver::SavedState st = solver::load_state(f);
    if (!st.shear) continue;  // before the shear
    const solver::Snapshot s =
        history.next(solver::make_snapshot(st.world, &*st.shear, ""), std::filesystem::path(f).filename().string());
    if (s.window) meter.add(s);
  }
  return meter.result();
}

}  // namespace ovaldem::run
