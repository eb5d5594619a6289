// SPDX-License-Identifier: MIT
#pragma once
// The strain windows of a run's saved states: a state's incremental field
// with its window's start found among the states beside it, and the active
// band over a run's states (analysis/strain_window.hpp and
// analysis/active_band.hpp measure; this reads the files).

#include <optional>
#include <string>
#include <vector>

#include "analysis/active_band.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::run {

// The incremental snapshot of `now`, the snapshot of the state file at
// `path`, over `window` strain, its start among the states beside it (a
// run's states/, oldest first). Throws std::runtime_error naming the file
// when it has no shear reference or no earlier sheared state beside it.
solver::Snapshot incremental_of_state(const std::string& path, const solver::Snapshot& now, double window);

// The meter over a shear's saved states (oldest first, as state_files
// lists them), each window's start found among them.
std::optional<analysis::ActiveBand> active_band_of_states(const std::vector<std::string>& files,
                                                          const analysis::ActiveBandRange& range,
                                                          double bin_diameters = 1.0);

}  // namespace ovaldem::run
