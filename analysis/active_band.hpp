// SPDX-License-Identifier: MIT
#pragma once
// The active shear band over a strain range (issue 27): the band of each
// window's incremental field (analysis/strain_window.hpp), tracked from one
// window to the next (measure_band's `previous`), and the mean and spread
// of every definition over the windows that lie in the range. The spread
// over windows says how steady the band is; how sure a width is across
// specimens is the seeds' business (run/interval.hpp).

#include <optional>
#include <string>
#include <vector>

#include "analysis/shear_zone.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::analysis {

struct ActiveBandRange {
  double window = 0.02;                     // strain
  double from_gamma = 0.2, to_gamma = 0.3;  // the windows lying in [from, to] count
};

// The band of one window, from its incremental snapshot.
struct WindowBand {
  double gamma0 = 0.0, gamma = 0.0;  // the window
  std::optional<BandWidth> band;     // [m]; centre a height in the world; none: no displacement band
  std::optional<double> rotation;    // the rotation width (d) [m]; none where flat
  double d = 0.0, plate_bottom = 0.0;
};

// Mean and sample standard deviation.
struct Spread {
  double mean = 0.0, sd = 0.0;
  int n = 0;
};
Spread spread_of(const std::vector<double>& values);

// Over the windows in the range, in mean diameters; the centre above the
// bottom plate.
struct ActiveBand {
  ActiveBandRange range;
  Spread centre, fwhm, w10_90, erf, rotation;
  int windows = 0;
};

class ActiveBandMeter {
 public:
  explicit ActiveBandMeter(ActiveBandRange range, double bin_diameters = 1.0);
  // An incremental snapshot, in the order of the shear: its band (none
  // where the window has none: a jump under 1% of a mean diameter).
  std::optional<WindowBand> add(const solver::Snapshot& incremental);
  // A window measured elsewhere (a movie's frame): kept when it lies in the range.
  void record(const WindowBand& w);
  // The band to track the next window's from.
  const BandWidth* previous() const { return previous_ ? &*previous_ : nullptr; }
  // None when no window with a band lies in the range.
  std::optional<ActiveBand> result() const;

 private:
  ActiveBandRange range_;
  double bin_;
  std::optional<BandWidth> previous_;
  std::vector<WindowBand> in_range_;
};

}  // namespace ovaldem::analysis
