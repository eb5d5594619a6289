// SPDX-License-Identifier: MIT
// `ovaldem demo`: the built-in default case end to end.

#include <cstdio>
#include <filesystem>

#include "apps/cli/builtin_case.hpp"  // generated: kBuiltinCase, apps/cases/monotonic-oval.toml
#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "run/case_file.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::cli {

int run_demo(const DemoOptions& options) {
  namespace fs = std::filesystem;
  run::Case c = run::parse_case(kBuiltinCase, "built-in case (apps/cases/monotonic-oval.toml)");
  if (options.threads > 0) c.threads = options.threads;
  const fs::path dir = options.out;
  run::MovieRequest movie;
  movie.movie = (dir / "shear-band.mp4").string();
  movie.every_strain = 0.002;  // 150 frames to gamma = 30%: 5 s at 30 fps
  std::printf("ovaldem demo: %s\n", c.description.c_str());
  std::printf("  (the paper's full size: %d elements; about a minute on 2 cores)\n", c.preparation.assembly.count);
  // The demo's folder is its own: a second demo replaces the first (and says so).
  run_case(c, dir.string(), movie, run::Existing::kOverwrite);

  // The final frame as a figure-quality PNG, with the paper's Fig. 6 arrows.
  const solver::SavedState final_state = solver::load_state((dir / "final.state").string());
  const solver::Snapshot snap = solver::make_snapshot(final_state.world, &*final_state.shear, c.name);
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  render::FigureOptions fig;
  fig.width = 1600;
  const render::Figure figure = render::render_figure(renderer, snap, fig);
  const std::string png = (dir / "final.png").string();
  render::write_png(png, figure.image, figure.metadata, fig.dpi);
  // And the active band: the displacement over the last 2% of strain, a
  // frame per saved state (1%), each 0..1 of the top plate's travel over
  // its window, so that the early frames are as readable as the late ones.
  run::MovieCommandOptions active;
  active.states_dir = (dir / "states").string();
  active.out = (dir / "active-band.mp4").string();
  active.color_by = "dux";
  active.window = c.output.window;
  active.fps = 10;
  active.band_panel = true;
  active.title = c.name;
  run_movie(active);
  std::printf(
      "\n  movie   %s (u_x since the start of shear)\n  movie   %s (u_x over the last %g of strain: the "
      "active band)\n  figure  %s\n  series  %s\n  summary %s\n",
      movie.movie.c_str(), active.out.c_str(), c.output.window, png.c_str(), (dir / "series.csv").string().c_str(),
      (dir / "summary.json").string().c_str());
  return 0;
}

Command demo_command() {
  return {"demo", "Built-in default case: monotonic shear of the paper's 1000 ovals -> movie, PNG, CSV",
          [](CLI::App& cmd) {
            auto o = std::make_shared<DemoOptions>();
            cmd.add_option("-o,--out", o->out, "output directory")->capture_default_str();
            options::add_threads_option(cmd, o->threads);
            return [o] { return run_demo(*o); };
          }};
}

}  // namespace ovaldem::cli
