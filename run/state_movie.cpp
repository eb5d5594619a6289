// SPDX-License-Identifier: MIT
#include "run/state_movie.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "analysis/strain_window.hpp"
#include "render/movie_sink.hpp"
#include "run/state_figure.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

long make_movie(const MovieCommandOptions& o) {
  namespace fs = std::filesystem;
  if (o.out.empty() && o.frames_dir.empty())
    throw std::invalid_argument("movie: give --out FILE.mp4 and/or --frames DIR");
  const std::vector<std::string> states = solver::state_files(o.states_dir);

  render::MovieOptions m;
  m.movie = o.out;
  m.frames_dir = o.frames_dir;
  m.figure.width = o.width;
  m.figure.quantity = render::parse_quantity(o.color_by);
  m.figure.colormap = o.colormap.empty() ? render::default_colormap(m.figure.quantity) : o.colormap;
  // An incremental field: each frame over the window before it, its start
  // among the earlier states.
  std::optional<analysis::WindowHistory> window;
  if (render::info(m.figure.quantity).window) window.emplace(o.window);
  m.figure.arrows = o.arrows;
  m.figure.forces = o.forces;
  m.video.fps = o.fps;
  m.video.crf = o.crf;
  m.video.threads = 0;       // nothing else runs: the encoder may take every core
  m.video.lookahead = true;  // and the memory for smaller files
  m.stress_panel = o.stress_panel;
  m.band_panel = o.band_panel;
  const std::string title = o.title.empty() ? fs::path(o.states_dir).filename().string() : o.title;
  if (!o.range.empty()) {
    m.figure.range = parse_range(o.range);
  } else {  // one range for the whole movie: the last state's (the largest displacements)
    const solver::SavedState last = solver::load_state(states.back());
    const solver::Snapshot s = solver::make_snapshot(last.world, last.shear ? &*last.shear : nullptr, title);
    m.figure.range = render::automatic_range(s, m.figure.quantity, m.figure.colormap);
  }
  if (o.stress_panel || o.band_panel) {  // fixed axes, over every state, so the curves stay put
    render::Series stress;
    render::BandHistory bands;
    for (const std::string& p : states) {
      const solver::SavedState st = solver::load_state(p);
      const solver::Snapshot s = solver::make_snapshot(st.world, st.shear ? &*st.shear : nullptr, title);
      if (!s.has_reference) continue;
      stress.x.push_back(100.0 * s.gamma);
      stress.y.push_back(s.tau / 1e3);
      if (const std::optional<analysis::BandWidth> b = analysis::snapshot_band(s))
        bands.add(100.0 * s.gamma, *b, s.y_bottom, analysis::mean_diameter(s));
    }
    m.panel = render::stress_panel_axes(stress);
    m.band_axes = render::band_axes(m.panel.gamma_percent, std::max(bands.top(), 1.0));
  }
  render::MovieSink sink(m);
  for (const std::string& p : states) {
    const solver::SavedState st = solver::load_state(p);
    const solver::Snapshot s = solver::make_snapshot(st.world, st.shear ? &*st.shear : nullptr, title);
    if (!window) {
      sink.consume(s);
    } else if (s.has_reference) {  // (states before the shear have no window)
      sink.consume(window->next(s, fs::path(p).filename().string()));
    }
  }
  sink.close();
  return sink.frames();
}

}  // namespace ovaldem::run
