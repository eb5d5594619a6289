#pragma once
// Anti-aliased 2D drawing on an Image (CPU): lines, arrows, markers. Used by
// the figure overlays and by the plots.

#include "render/image.hpp"

namespace ovaldem::render {

// A line of width w [px] between pixel-space points (x right, y down),
// coverage from the distance to the segment; only columns [clip_x0, clip_x1).
void draw_line(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c,
               int clip_x0 = -1000000, int clip_x1 = 1000000);
void draw_arrow(Image& img, double x0, double y0, double x1, double y1, double w, Rgb c, int clip_x0,
                int clip_x1);
// A filled disk of radius r [px].
void draw_dot(Image& img, double x, double y, double r, Rgb c);

}  // namespace ovaldem::render
