// `ovaldem render`: a state file to a figure-quality PNG.

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "apps/commands.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"
#include "solver/strain_window.hpp"

namespace ovaldem::app {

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

int run_render(const RenderOptions& o) {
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
  const SavedState saved = load_state(o.state);
  const std::string title = o.title.empty() ? std::filesystem::path(o.state).stem().string() : o.title;
  Snapshot snap = make_snapshot(saved.world, saved.shear ? &*saved.shear : nullptr, title);
  if (render::info(fig.quantity).window) snap = incremental_of_state(o.state, snap, o.window);
  if (!snap.has_reference && render::info(fig.quantity).reference)
    std::fprintf(stderr, "ovaldem: note: %s has no shear reference; displacements and rotations are zero\n",
                 o.state.c_str());
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  const render::Figure figure = render::render_figure(renderer, snap, fig);
  render::write_png(o.out, figure.image, figure.metadata, fig.dpi);
  std::printf("wrote %s (%d x %d px, %s in [%g, %g])\n", o.out.c_str(), figure.image.width,
              figure.image.height, o.color_by.c_str(), figure.range.first, figure.range.second);
  return 0;
}

}  // namespace ovaldem::app
