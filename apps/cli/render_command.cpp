// SPDX-License-Identifier: MIT
// `ovaldem render`: a state file to a figure-quality PNG.

#include <cstdio>
#include <filesystem>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/option_tables.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::cli {

int run_render(const run::RenderOptions& o) {
  const solver::SavedState saved = solver::load_state(o.state);
  const solver::Snapshot snap = solver::make_snapshot(saved.world, saved.shear ? &*saved.shear : nullptr,
                                                      std::filesystem::path(o.state).stem().string());
  const render::Figure figure = run::render_figure_of(o, snap);
  render::write_png(o.out, figure.image, figure.metadata, o.dpi);
  std::printf("wrote %s (%d x %d px, %s in [%g, %g])\n", o.out.c_str(), figure.image.width, figure.image.height,
              o.color_by.c_str(), figure.range.first, figure.range.second);
  return 0;
}

Command render_command() {
  return {"render", "Render a state file to a figure-quality PNG", [](CLI::App& cmd) {
            auto o = std::make_shared<run::RenderOptions>();
            cmd.add_option("state", o->state, "state file (from run, prepare or shear)")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "PNG to write")->required();
            options::add_render_options(cmd, *o);
            return [o] { return run_render(*o); };
          }};
}

}  // namespace ovaldem::cli
