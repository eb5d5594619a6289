// SPDX-License-Identifier: MIT
// `ovaldem render`: a state file to a figure-quality PNG.

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "analysis/strain_window.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/option_tables.hpp"
#include "apps/cli/options.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "run/progress.hpp"
#include "run/state_windows.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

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

render::Figure render_figure_of(const RenderOptions& o, Snapshot snap) {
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

int run_render(const RenderOptions& o) {
  const SavedState saved = load_state(o.state);
  const Snapshot snap =
      make_snapshot(saved.world, saved.shear ? &*saved.shear : nullptr, std::filesystem::path(o.state).stem().string());
  const render::Figure figure = render_figure_of(o, snap);
  render::write_png(o.out, figure.image, figure.metadata, o.dpi);
  std::printf("wrote %s (%d x %d px, %s in [%g, %g])\n", o.out.c_str(), figure.image.width, figure.image.height,
              o.color_by.c_str(), figure.range.first, figure.range.second);
  return 0;
}

void add_render_options(CLI::App& cmd, RenderOptions& o) {
  add_color_by_option(cmd, o.color_by);
  add_window_option(cmd, o.window, "; its start among the states beside STATE")->capture_default_str();
  add_colormap_option(cmd, o.colormap,
                      "viridis, coolwarm (diverging) or grey (default: coolwarm for drotation, else viridis)");
  cmd.add_option("--range", o.range,
                 "colour range LO:HI in the quantity's unit (default: the data's; symmetric about 0 for coolwarm)");
  cmd.add_option("--width", o.width, "image width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  cmd.add_option("--dpi", o.dpi, "resolution written to the PNG (pHYs)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd.add_option("--title", o.title, "title (default: the state file's name)");
  cmd.add_flag("--arrows", o.arrows, "displacement arrows from the reference (paper Fig. 6)");
  cmd.add_flag("--no-outline", o.no_outline, "no element outlines");
  cmd.add_flag("--forces", o.forces, "force chains: segments between contacting centres, width by normal force");
  cmd.add_option("--force-cap", o.force_cap, "normal force [N] drawn at full width (default: 3x the mean)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--zoom", o.zoom, "show 1/ZOOM of the cell's width and height")
      ->check(CLI::Range(1.0, 64.0))
      ->capture_default_str();
  cmd.add_option("--centre,--center", o.centre_mm, "the zoomed window's centre X,Y [mm]")->delimiter(',')->expected(2);
}

Command render_command() {
  return {"render", "Render a state file to a figure-quality PNG", [](CLI::App& cmd) {
            auto o = std::make_shared<RenderOptions>();
            cmd.add_option("state", o->state, "state file (from run, prepare or shear)")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "PNG to write")->required();
            add_render_options(cmd, *o);
            return [o] { return run_render(*o); };
          }};
}

}  // namespace ovaldem::app
