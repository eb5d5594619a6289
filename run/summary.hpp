// SPDX-License-Identifier: MIT
#pragma once
// summary.json of a run: the specimen, the loading, the results (friction,
// cycles, liquefaction), the regime and energy balance, the final and the
// active shear band, and the wall time; and the lines `ovaldem run` prints.

#include <filesystem>
#include <optional>
#include <vector>

#include "analysis/active_band.hpp"
#include "run/case_file.hpp"
#include "run/run_case.hpp"
#include "solver/shear_test.hpp"
#include "solver/world.hpp"

namespace ovaldem::run {

// The shear zone at the end of the run, from the particles (as `ovaldem
// band final.state`: bins of one mean diameter), in mean diameters.
// With the active band, the final state's void ratio inside it (its mean
// centre and FWHM) and outside it (analysis/band_voids.hpp).
struct FinalBand {
  bool measured = false;
  double fwhm_d = 0.0, w10_90_d = 0.0, erf_d = 0.0, centre_mm = 0.0;
  bool voids = false;
  double band_void_ratio = 0.0, outside_void_ratio = 0.0;
};
FinalBand final_band(const solver::World& world, const solver::ShearTest& test,
                     const std::optional<analysis::ActiveBand>& active);

// The active band over the last third of a monotonic shear (where the
// large-strain friction is taken too), from the run's states in dir/states:
// the band of each window of output.window strain between two of them,
// tracked (analysis/active_band.hpp). None without states or a band.
std::optional<analysis::ActiveBand> run_active_band(const std::filesystem::path& dir, const Case& c);

// Writes dir/summary.json (under a temporary name, renamed when complete).
void write_summary(const std::filesystem::path& dir, const Case& c, const CaseResult& r, const solver::ShearSummary& s,
                   const std::vector<solver::ShearSample>& samples, const FinalBand& band,
                   const std::optional<analysis::ActiveBand>& active);

// Every key write_summary may write, with what it holds.
struct SummaryKey {
  std::string key, what;
};
const std::vector<SummaryKey>& summary_keys();

// The results on stdout (unless quiet).
void print_summary(const Case& c, const solver::ShearSummary& s, bool quiet);

}  // namespace ovaldem::run
