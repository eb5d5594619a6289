// SPDX-License-Identifier: MIT
#pragma once
// An 8-bit RGB image, rows top to bottom.

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace ovaldem::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
      rgb[i] = fill[0];
      rgb[i + 1] = fill[1];
      rgb[i + 2] = fill[2];
    }
  }
  std::uint8_t* at(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* at(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  Rgb pixel(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return {p[0], p[1], p[2]};
  }
  // Blend `c` over the pixel with coverage alpha in [0, 1].
  void blend(int x, int y, Rgb c, double alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height || alpha <= 0.0) return;
    std::uint8_t* p = at(x, y);
    for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(p[k] + (c[k] - p[k]) * alpha + 0.5);
  }
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) {
        std::uint8_t* p = at(x, y);
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
      }
  }
};

// `right` joined to the right of `left` (side panels), on white where one is
// lower than the other.
inline Image beside(const Image& left, const Image& right) {
  Image out(left.width + right.width, std::max(left.height, right.height), {255, 255, 255});
  for (int y = 0; y < left.height; ++y) std::copy_n(left.at(0, y), 3 * left.width, out.at(0, y));
  for (int y = 0; y < right.height; ++y) std::copy_n(right.at(0, y), 3 * right.width, out.at(left.width, y));
  return out;
}

}  // namespace ovaldem::render
