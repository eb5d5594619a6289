// SPDX-License-Identifier: MIT
// The movie and PNG frames of a shear (run/shear_output.hpp), rendered on
// their own thread with a colour range fixed for the whole run (the
// largest |u_x| the strain history can reach).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "analysis/strain_window.hpp"
#include "render/movie_sink.hpp"
#include "render/ticks.hpp"
#include "run/shear_output.hpp"
#include "solver/snapshot_sink.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

namespace {

render::MovieOptions movie_options(const Case& c, const MovieRequest& m, const solver::ShearTest& test) {
  render::MovieOptions o;
  o.movie = m.movie;
  o.frames_dir = m.frames_dir;
  o.figure.width = m.width;
  o.figure.quantity = render::parse_quantity(m.color_by);
  const bool cyclic = c.shear.loading != solver::ShearParams::Loading::kMonotonic;
  o.figure.colormap = !m.colormap.empty() ? m.colormap : cyclic ? "coolwarm" : "viridis";
  const auto [gamma_lo, gamma_hi] = solver::gamma_extent(c.shear);
  if (o.figure.quantity == render::Quantity::kUx)
    o.figure.range = {1e3 * test.state().height * gamma_lo, 1e3 * test.state().height * gamma_hi};
  o.video.fps = m.fps;
  o.video.crf = m.crf;
  o.stress_panel = m.stress_panel;
  o.figure.forces = m.forces;
  // Panel axes for the whole strain history; tau's grows with the run.
  o.panel.gamma_percent = render::nice_axis(100.0 * gamma_lo, 100.0 * gamma_hi);
  o.band_panel = m.band_panel;
  const double d_mean = 0.5 * (c.preparation.assembly.d_min + c.preparation.assembly.d_max);
  o.band_axes = render::band_axes(o.panel.gamma_percent, test.state().height / d_mean);
  return o;
}

// Frames of the shear before `step` for a resumed run's movie, from the
// snapshots in states/ (the killed run's frames are in its .part movie,
// which is not continued). Returns how many.
int replay_frames(solver::SnapshotSink& sink, const fs::path& states, long step, const std::string& name) {
  std::vector<std::string> files;
  try {
    files = solver::state_files(states.string());
  } catch (const std::runtime_error&) {  // none saved
    return 0;
  }
  int n = 0;
  for (const std::string& f : files) {
    const solver::SavedState s = solver::load_state(f);
    if (!s.shear || s.world.step_count() >= step) break;
    sink.consume(solver::make_snapshot(s.world, &*s.shear, name));
    ++n;
  }
  return n;
}

}  // namespace

std::unique_ptr<ShearOutput> frames_output(const ShearRun& run) {
  const MovieRequest& m = run.movie;
  if (!m.wanted()) return nullptr;
  // The frames are rendered beside the solver: one llvmpipe thread, not one
  // per core, is what keeps the movie from slowing it (measured: the shear
  // with a 1920-px movie took 1.16x its time without; 1.08x so). (Read when
  // the first GL context is made, on the movie's thread; a user's own
  // setting wins.)
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  const render::MovieOptions o = movie_options(run.c, m, run.test);
  std::unique_ptr<solver::SnapshotSink> sink = std::make_unique<render::MovieSink>(o);
  // An incremental field's frames, each over the window before it (its
  // band panel then shows the active band).
  if (render::info(o.figure.quantity).window)
    sink = std::make_unique<analysis::WindowedSink>(std::move(sink), m.window > 0.0 ? m.window : run.c.output.window);
  sink = std::make_unique<solver::AsyncSink>(std::move(sink), 4);
  if (run.k_start > 0) {
    const int n = replay_frames(*sink, run.dir / "states", run.world.step_count(), run.c.name);
    if (!run.watcher.quiet)
      std::printf("  movie: %d frames before the resume point re-made from %s/states, then every %s\n", n,
                  run.dir.string().c_str(), m.every_strain > 0.0 ? "--every-strain" : "--every steps");
  }
  const double rate = run.c.shear.strain_rate * run.c.world.dt;
  const long every =
      m.every_strain > 0.0 ? std::max(1L, std::lround(m.every_strain / rate)) : std::max(1L, m.every_steps);
  return std::make_unique<SnapshotOutput>(run, std::move(sink), every);
}

}  // namespace ovaldem::run
