// SPDX-License-Identifier: MIT
#include "analysis/band_voids.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace ovaldem::analysis {

BandVoids band_void_ratios(const solver::Snapshot& s, double centre, double height) {
  // The specimen between the layers (the plates where none is glued).
  double sum[3] = {0.0, 0.0, 0.0};
  int count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < s.size(); ++i) {
    sum[s.layer[i]] += s.y[i];
    ++count[s.layer[i]];
  }
  const double low = count[solver::kBottomLayer] ? sum[solver::kBottomLayer] / count[solver::kBottomLayer] : s.y_bottom;
  const double high = count[solver::kTopLayer] ? sum[solver::kTopLayer] / count[solver::kTopLayer] : s.y_top;
  const double band_low = std::max(low, centre - 0.5 * height), band_high = std::min(high, centre + 0.5 * height);
  BandVoids v;
  double solid_in = 0.0, solid_out = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.layer[i] != solver::kFree || s.y[i] < low || s.y[i] >= high) continue;
    const double area = std::numbers::pi * s.a[i] * s.b[i];
    if (s.y[i] >= band_low && s.y[i] < band_high) {
      solid_in += area;
      ++v.elements_inside;
    } else {
      solid_out += area;
      ++v.elements_outside;
    }
  }
  if (v.elements_inside == 0 || v.elements_outside == 0)
    throw std::invalid_argument("the band or the rest of the specimen holds no element");
  const double strip = s.width * (band_high - band_low), rest = s.width * (high - low) - strip;
  v.inside = (strip - solid_in) / solid_in;
  v.outside = (rest - solid_out) / solid_out;
  return v;
}

}  // namespace ovaldem::analysis
