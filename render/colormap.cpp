// SPDX-License-Identifier: MIT
#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ovaldem::render {

Colormap Colormap::named(const std::string& name) {
  if (name == "viridis")  // matplotlib viridis at t = 0, 0.1, ..., 1
    return Colormap(name, {{68, 1, 84},
                           {72, 36, 117},
                           {65, 68, 135},
                           {53, 95, 141},
                           {42, 120, 142},
                           {33, 145, 140},
                           {34, 168, 132},
                           {68, 191, 112},
                           {122, 209, 81},
                           {189, 223, 38},
                           {253, 231, 37}});
  if (name == "coolwarm")  // Moreland (2009) at t = 0, 0.25, 0.5, 0.75, 1
    return Colormap(name, {{59, 76, 192}, {141, 176, 254}, {221, 221, 221}, {244, 154, 123}, {180, 4, 38}});
  if (name == "grey") return Colormap(name, {{20, 20, 20}, {235, 235, 235}});
  throw std::invalid_argument("unknown colormap '" + name + "' (use viridis, coolwarm or grey)");
}

std::vector<std::string> Colormap::names() { return {"viridis", "coolwarm", "grey"}; }

Rgb Colormap::at(double t) const {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double s = t * static_cast<double>(stops_.size() - 1);
  const std::size_t k = std::min(stops_.size() - 2, static_cast<std::size_t>(s));
  const double f = s - static_cast<double>(k);
  Rgb c;
  for (int i = 0; i < 3; ++i)
    c[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(
        stops_[k][static_cast<std::size_t>(i)] * (1.0 - f) + stops_[k + 1][static_cast<std::size_t>(i)] * f));
  return c;
}

std::optional<double> Colormap::invert(Rgb c, double tolerance) const {
  // Nearest point on each linear segment of the map, in RGB space.
  double best_d2 = tolerance * tolerance, best_t = -1.0;
  const double n = static_cast<double>(stops_.size() - 1);
  for (std::size_t k = 0; k + 1 < stops_.size(); ++k) {
    double seg[3], rel[3], len2 = 0.0, dot = 0.0;
    for (int i = 0; i < 3; ++i) {
      seg[i] = stops_[k + 1][static_cast<std::size_t>(i)] - stops_[k][static_cast<std::size_t>(i)];
      rel[i] = c[static_cast<std::size_t>(i)] - stops_[k][static_cast<std::size_t>(i)];
      len2 += seg[i] * seg[i];
      dot += seg[i] * rel[i];
    }
    const double f = len2 > 0.0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) d2 += (rel[i] - f * seg[i]) * (rel[i] - f * seg[i]);
    if (d2 <= best_d2) {
      best_d2 = d2;
      best_t = (static_cast<double>(k) + f) / n;
    }
  }
  if (best_t < 0.0) return std::nullopt;
  return best_t;
}

}  // namespace ovaldem::render
