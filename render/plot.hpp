// SPDX-License-Identifier: MIT
#pragma once
// Line plots for the paper's curves (tau against gamma, tau against sigma_v;
// Figs. 5, 8-11) and a study's results (means with their spread): axes with
// round ticks covering the data, labels with units, a title, a legend in
// the corner with the least data, an optional grid, lettered markers.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/image.hpp"
#include "render/ticks.hpp"

namespace ovaldem::render {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> y_lo, y_hi;  // optional: a bar from y_lo to y_hi at each point (a spread)
  std::vector<double> x_lo, x_hi;  // optional: the same, horizontal
  bool line = true;                // the points joined
  double dot = 0.0;                // a dot of this radius [line widths] at each point (0: none)
  bool faint = false;              // the series' colour lightened (individual samples behind a mean)
  int colour = -1;                 // index into the palette (series_colour); -1: the series' own index
};

struct Marker {
  double x, y;
  std::string label;  // e.g. "A", "B", ... at the cycle peaks
  std::size_t series = 0;
};

struct PlotOptions {
  int width = 1200, height = 900;
  std::string title, x_label, y_label;
  bool grid = true;
  int font = 0;  // text height [px]; 0: height / 38
  std::vector<Marker> markers;
  // An optional current point (a movie's side panel): a dot on series 0.
  std::optional<std::pair<double, double>> current;
  std::optional<Axis> x_axis, y_axis;  // default: round axes covering the data
  // A logarithmic x axis: decades labelled, 2-9 ticked between (x > 0;
  // x_axis, if given, in decades: {lo, hi, 1}).
  bool log_x = false;
};

// A label's box on the image [px]: x0 <= x < x1, y0 <= y < y1.
struct LabelBox {
  double x0, y0, x1, y1;
  bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct Plot {
  Image image;
  Axis x, y;
  double left, right, top, bottom;      // plot area [px], rows top-down
  std::vector<LabelBox> marker_labels;  // where the markers' labels went, in their order
  // Data coordinates to pixel coordinates (x right, y down).
  std::pair<double, double> pixel(double xv, double yv) const {
    return {left + (xv - x.lo) / (x.hi - x.lo) * (right - left), bottom - (yv - y.lo) / (y.hi - y.lo) * (bottom - top)};
  }
};

// Throws std::invalid_argument for sizes outside 200..16384, or no data
// unless both axes are given.
Plot draw_plot(const std::vector<Series>& series, const PlotOptions& options);

// The colour of series k (a colour-blind-safe qualitative palette).
Rgb series_colour(std::size_t k);

}  // namespace ovaldem::render
