// SPDX-License-Identifier: MIT
#pragma once
// Round tick spacings and axis ranges (1, 2, 2.5 or 5 times a power of ten).

#include <cmath>
#include <cstdio>
#include <string>

namespace ovaldem::render {

// The round spacing giving about `target` intervals over [lo, hi].
inline double tick_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  if (!(raw > 0.0)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1.0 - 1e-12)) return m * mag;
  return 10.0 * mag;
}

// A tick's number as figures print it: %g, 0 for a rounding residue near
// zero, and a true minus sign (U+2212), not a hyphen, before negatives.
inline std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::abs(v));
  return (v < 0.0 ? "\xe2\x88\x92" : "") + std::string(buf);
}

struct Axis {
  double lo, hi, step;  // covering the data; ticks at the multiples of step inside
};

// An axis that hugs the data: each end at the next multiple of the step
// outward when that leaves at most half a step empty, else 4% of the span
// beyond the data (so data ending at -5 on a step of 100 gets no empty
// tick down to -100).
inline Axis nice_axis(double lo, double hi, int target = 5) {
  if (!(hi > lo)) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= pad;
    hi += pad;
  }
  const double step = tick_step(lo, hi, target);
  const double pad = 0.04 * (hi - lo);
  const double round_lo = std::floor(lo / step + 1e-9) * step, round_hi = std::ceil(hi / step - 1e-9) * step;
  return {lo - round_lo <= 0.5 * step ? round_lo : lo - pad, round_hi - hi <= 0.5 * step ? round_hi : hi + pad, step};
}

}  // namespace ovaldem::render
