// SPDX-License-Identifier: MIT
#include "render/draw.hpp"

#include <algorithm>
#include <cmath>

namespace ovaldem::render {

void draw_line(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c, ClipBox clip) {
  const int xa = std::max({clip.x0, 0, static_cast<int>(std::floor(std::min(x0, x1) - w))});
  const int xb = std::min({clip.x1 - 1, img.width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + w))});
  const int ya = std::max({clip.y0, 0, static_cast<int>(std::floor(std::min(y0, y1) - w))});
  const int yb = std::min({clip.y1 - 1, img.height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + w))});
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0.0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      img.blend(x, y, c, std::clamp(0.5 * w + 0.5 - d, 0.0, 1.0));
    }
}

void draw_arrow(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c, ClipBox clip) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len < 0.5) return;
  draw_line(img, x0, y0, x1, y1, w, c, clip);
  const double head = std::min(0.35 * len, 4.0 * w + 3.0);
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  for (double s : {-1.0, 1.0}) {
    const double hx = x1 - head * (ux * 0.87 - s * uy * 0.5), hy = y1 - head * (uy * 0.87 + s * ux * 0.5);
    draw_line(img, x1, y1, hx, hy, w, c, clip);
  }
}

void draw_dot(Image& img, double x, double y, double r, Rgb c) {
  for (int py = static_cast<int>(std::floor(y - r - 1)); py <= static_cast<int>(std::ceil(y + r + 1)); ++py)
    for (int px = static_cast<int>(std::floor(x - r - 1)); px <= static_cast<int>(std::ceil(x + r + 1)); ++px) {
      const double d = std::hypot(px + 0.5 - x, py + 0.5 - y);
      img.blend(px, py, c, std::clamp(r + 0.5 - d, 0.0, 1.0));
    }
}

}  // namespace ovaldem::render
