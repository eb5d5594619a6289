// SPDX-License-Identifier: MIT
#pragma once
// The figure of a state as `ovaldem render` and Python's render() make it:
// the request (the command's options past its input and output) and the
// figure it gives.

#include <string>
#include <utility>
#include <vector>

#include "render/figure.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::run {

struct RenderOptions {
  std::string state, out, color_by = "ux", colormap, range, title;  // colormap "": the quantity's
  double window = 0.02;  // dux, drotation: the strain window, its start among the state's sibling states
  int width = 1600, dpi = 300;
  bool arrows = false, no_outline = false, forces = false;
  double force_cap = 0.0;  // [N]; 0: automatic
  double zoom = 1.0;
  std::vector<double> centre_mm;  // empty or {x, y}
};
// The figure of a state (options.state its file, where a strain window's
// start is found, or "" for one in memory; options.out unused).
render::Figure render_figure_of(const RenderOptions& options, solver::Snapshot snap);
// "LO:HI" -> (LO, HI); throws std::invalid_argument naming the text.
std::pair<double, double> parse_range(const std::string& text);

}  // namespace ovaldem::run
