// SPDX-License-Identifier: MIT
#pragma once
// Ellipses as instanced quads with an analytic inside test and analytic
// anti-aliasing in the fragment shader: exact shapes at any resolution
// (measured here: ~10x faster than triangle fans on llvmpipe, and MSAA is not
// needed). Draws into an off-screen framebuffer and reads it back.

#include <memory>
#include <vector>

#include "render/gl_context.hpp"
#include "render/image.hpp"

namespace ovaldem::render {

// One ellipse in pixel coordinates, origin at the image's bottom-left.
struct EllipseInstance {
  float cx, cy;  // centre [px]
  float a, b;    // semi-axes [px]
  float cos_t, sin_t;
  float r, g, b_;  // fill colour in [0, 1]
};

struct PixelRect {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1), origin bottom-left
};

class EllipseRenderer {
 public:
  explicit EllipseRenderer(GlContext& context);
  ~EllipseRenderer();
  EllipseRenderer(const EllipseRenderer&) = delete;
  EllipseRenderer& operator=(const EllipseRenderer&) = delete;

  // Draws into a width x height image (1..16384 each; throws
  // std::invalid_argument otherwise), clipped to `clip`, on `background`.
  // outline_px > 0 draws an outline of that width inside each edge. The
  // framebuffer is kept between frames of one size (not thread-safe).
  Image draw(int width, int height, Rgb background, const std::vector<EllipseInstance>& ellipses, PixelRect clip,
             float outline_px, Rgb outline) const;

  static constexpr int kMaxSize = 16384;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ovaldem::render
