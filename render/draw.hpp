// SPDX-License-Identifier: MIT
#pragma once
// Anti-aliased 2D drawing on an Image (CPU): lines, arrows, markers. Used by
// the figure overlays and by the plots.

#include "render/image.hpp"

namespace ovaldem::render {

// The ink of the figures' and the plots' lines, ticks and labels.
constexpr Rgb kInk{25, 25, 25};

// The pixels [x0, x1) x [y0, y1) (rows down) that drawing may touch.
struct ClipBox {
  int x0 = -1000000, y0 = -1000000, x1 = 1000000, y1 = 1000000;
};

// A line of width w [px] between pixel-space points (x right, y down),
// coverage from the distance to the segment, inside `clip`.
void draw_line(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c, ClipBox clip = {});
void draw_arrow(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c, ClipBox clip);
// A filled disk of radius r [px].
void draw_dot(Image& img, double x, double y, double r, Rgb c);

}  // namespace ovaldem::render
