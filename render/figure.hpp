// SPDX-License-Identifier: MIT
#pragma once
// A figure of a snapshot: the specimen's elements coloured by a quantity,
// the plates, a colorbar with ticks and a label with units, a scale bar in
// mm, a title line, optional displacement arrows (paper Fig. 6), and the
// metadata that makes the PNG self-describing.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/ellipse_renderer.hpp"
#include "render/png_io.hpp"
#include "render/quantity.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::render {

struct FigureOptions {
  int width = 1600;  // image width [px]; height follows the cell
  Quantity quantity = Quantity::kUx;
  std::string colormap = "viridis";
  // In the shown unit; automatic: min..max of the data, or -m..m with
  // m = max |value| for a diverging colormap (zero at its neutral middle).
  std::optional<std::pair<double, double>> range;
  bool outline = true;
  bool arrows = false;
  // Force chains: a segment between the centres of every two elements in
  // contact (and from a centre to its plate contact), its width
  // proportional to the normal force, kForceWidth mean diameters at
  // force_cap and above; automatic cap: kForceCapOfMean times the mean
  // normal force of the pair contacts.
  bool forces = false;
  std::optional<double> force_cap;  // [N]
  int dpi = 300;
  // Zoom into the cell: the window shows 1/zoom of the cell's width and
  // height around `centre` (world metres; default the cell's middle), moved
  // as little as needed to stay inside the cell. The image keeps the size
  // of the whole cell's figure, so zooming never changes a movie's frame.
  double zoom = 1.0;
  std::optional<std::pair<double, double>> centre;
  // The highest world y shown [m]; default: the top plate, or the highest
  // element without one. Fixed, it keeps the frame size through a
  // deposition, where neither stays put.
  std::optional<double> top;
};

constexpr double kMaxZoom = 64.0;
constexpr double kForceWidth = 0.3;  // mean diameters
constexpr double kForceCapOfMean = 3.0;

// The width [px] a force chain's segment of normal force fn [N] is drawn
// with, at `px_per_diameter` and cap [N].
double force_width(double fn, double cap, double px_per_diameter);

// The world window a figure shows [m]: x in [x0, x1], y in [y0, y1].
struct Window {
  double x0, x1, y0, y1;
};

struct Figure {
  Image image;
  Metadata metadata;
  std::pair<double, double> range;  // the range used, in the shown unit
  double force_cap = 0.0;           // [N], with options.forces
  Window window{};                  // the world window it shows
};

// The image size render_figure gives, without rendering (width, height).
std::pair<int, int> figure_size(const solver::Snapshot& s, const FigureOptions& options);

// Where the figure of `s` ends by default: the top plate, or the highest
// element without one [m].
double default_top(const solver::Snapshot& s);

// The automatic colour range of `options.range` for this snapshot.
std::pair<double, double> automatic_range(const solver::Snapshot& s, Quantity q, const std::string& colormap);

Figure render_figure(const EllipseRenderer& renderer, const solver::Snapshot& snapshot, const FigureOptions& options);

}  // namespace ovaldem::render
