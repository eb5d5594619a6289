// SPDX-License-Identifier: MIT
#include "run/state_figure.hpp"

#include <stdexcept>

#include "render/gl_context.hpp"
#include "run/progress.hpp"
#include "run/state_windows.hpp"

namespace ovaldem::run {

std::pair<double, double> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    std::size_t used_lo = 0, used_hi = 0;
    const std::string lo_text = text.substr(0, colon), hi_text = text.substr(colon + 1);
    const double lo = std::stod(lo_text, &used_lo), hi = std::stod(hi_text, &used_hi);
    if (used_lo != lo_text.size() || used_hi != hi_text.size() || !(hi > lo)) throw std::invalid_argument("");
    return {lo, hi};
  } catch (const std::exception&) {
    throw std::invalid_argument("--range '" + text + "': expected LO:HI with LO < HI, e.g. -2.5:10");
  }
}

render::Figure render_figure_of(const RenderOptions& o, solver::Snapshot snap) {
  render::FigureOptions fig;
  fig.width = o.width;
  fig.quantity = render::parse_quantity(o.color_by);
  fig.colormap = o.colormap.empty() ? render::default_colormap(fig.quantity) : o.colormap;
  if (!o.range.empty()) fig.range = parse_range(o.range);
  fig.outline = !o.no_outline;
  fig.arrows = o.arrows;
  fig.forces = o.forces;
  if (o.force_cap > 0.0) fig.force_cap = o.force_cap;
  fig.dpi = o.dpi;
  fig.zoom = o.zoom;
  if (o.centre_mm.size() == 2) fig.centre = std::pair{o.centre_mm[0] * 1e-3, o.centre_mm[1] * 1e-3};
  if (!o.title.empty()) snap.case_name = o.title;
  if (render::info(fig.quantity).window) {
    if (o.state.empty())
      throw std::invalid_argument(o.color_by + " needs a state loaded from a file (its window's start lies beside it)");
    snap = incremental_of_state(o.state, snap, o.window);
  }
  if (!snap.has_reference && render::info(fig.quantity).reference)
    note("%s has no shear reference; displacements and rotations are zero",
         o.state.empty() ? "the state" : o.state.c_str());
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  return render::render_figure(renderer, snap, fig);
}

}  // namespace ovaldem::run
