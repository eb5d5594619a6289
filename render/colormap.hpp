// SPDX-License-Identifier: MIT
#pragma once
// Perceptual colormaps, as piecewise-linear interpolation between published
// stops: viridis (matplotlib, the default; sequential), coolwarm (Moreland's
// diverging map, for signed quantities) and grey. The frame-based shear-zone
// measurement inverts them, so they live here and nowhere else.

#include <optional>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace ovaldem::render {

class Colormap {
 public:
  // "viridis", "coolwarm" or "grey"; throws std::invalid_argument otherwise.
  static Colormap named(const std::string& name);
  static std::vector<std::string> names();

  const std::string& name() const { return name_; }
  // Diverging maps put zero at their neutral middle (automatic ranges are
  // symmetric about zero for them).
  bool diverging() const { return name_ == "coolwarm"; }
  // t in [0, 1] (clamped) -> colour.
  Rgb at(double t) const;
  // The t whose colour is nearest to c, when within `tolerance` (8-bit
  // units, Euclidean); none for colours the map does not produce.
  std::optional<double> invert(Rgb c, double tolerance = 3.0) const;

 private:
  Colormap(std::string name, std::vector<Rgb> stops) : name_(std::move(name)), stops_(std::move(stops)) {}
  std::string name_;
  std::vector<Rgb> stops_;
};

}  // namespace ovaldem::render
