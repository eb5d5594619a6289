// SPDX-License-Identifier: MIT
#include "analysis/active_band.hpp"

#include <cmath>
#include <stdexcept>

#include "analysis/strain_window.hpp"

namespace ovaldem::analysis {

Spread spread_of(const std::vector<double>& v) {
  Spread s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (const double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (const double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

ActiveBandMeter::ActiveBandMeter(ActiveBandRange range, double bin_diameters) : range_(range), bin_(bin_diameters) {
  if (!(range.window > 0.0) || !(range.to_gamma > range.from_gamma))
    throw std::invalid_argument("the active band needs a window > 0 and a strain range FROM < TO");
}

std::optional<WindowBand> ActiveBandMeter::add(const solver::Snapshot& s) {
  if (!s.window) throw std::invalid_argument("the active band is measured on incremental snapshots");
  const std::optional<BandWidth> b = snapshot_band(s, bin_, previous_ ? &*previous_ : nullptr);
  if (!b) return std::nullopt;
  WindowBand w;
  w.gamma0 = s.window->gamma0;
  w.gamma = s.gamma;
  w.band = *b;
  w.d = mean_diameter(s);
  w.plate_bottom = s.y_bottom;
  try {
    w.rotation = rotation_width(rotation_profile(s, bin_ * w.d));
  } catch (const std::invalid_argument&) {  // no rotation band (a window without spin)
  }
  record(w);
  return w;
}

void ActiveBandMeter::record(const WindowBand& w) {
  if (w.band) previous_ = w.band;
  // A window lies in the range when both its ends do (1% of a window of
  // slack: states are saved at the first step past their strain).
  const double slack = 0.01 * range_.window;
  if (w.gamma0 >= range_.from_gamma - slack && w.gamma <= range_.to_gamma + slack) in_range_.push_back(w);
}

std::optional<ActiveBand> ActiveBandMeter::result() const {
  if (in_range_.empty()) return std::nullopt;
  std::vector<double> centre, fwhm, w10_90, erf, rotation;
  for (const WindowBand& w : in_range_) {
    if (w.band) {
      centre.push_back((w.band->centre - w.plate_bottom) / w.d);
      fwhm.push_back(w.band->fwhm / w.d);
      w10_90.push_back(w.band->w10_90 / w.d);
      erf.push_back(w.band->erf / w.d);
    }
    if (w.rotation) rotation.push_back(*w.rotation / w.d);
  }
  ActiveBand a;
  a.range = range_;
  a.centre = spread_of(centre);
  a.fwhm = spread_of(fwhm);
  a.w10_90 = spread_of(w10_90);
  a.erf = spread_of(erf);
  a.rotation = spread_of(rotation);
  a.windows = static_cast<int>(in_range_.size());
  return a;
}

}  // namespace ovaldem::analysis
