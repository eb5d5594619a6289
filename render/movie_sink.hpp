// SPDX-License-Identifier: MIT
#pragma once
// A snapshot sink that renders figures and writes them as a movie and/or a
// PNG sequence (each frame self-describing, as from `ovaldem render`). The
// GL context is made on first use, on the thread that consumes (run it
// behind an AsyncSink so that the solver keeps stepping).
//
// A movie describes itself as its PNG frames do (issue 19): the container
// carries the first frame's metadata but the per-frame keys (Step, Time,
// Gamma) as MP4 tags, and FramesTable names a sidecar MOVIE.frames.csv
// beside it with one row per frame: `frame` (0-based) and every key of the
// figure's metadata, as in the frame's PNG. The sidecar grows as
// MOVIE.frames.csv.part beside the movie's .part (a killed run's rows match
// the frames it kept) and takes its name when the movie does.

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/band_history.hpp"
#include "render/figure.hpp"
#include "render/plot.hpp"
#include "render/stress_panel.hpp"
#include "render/video_encoder.hpp"
#include "solver/snapshot_sink.hpp"

namespace ovaldem::render {

struct MovieOptions {
  std::string movie;       // MP4 path; empty: none
  std::string frames_dir;  // PNG sequence directory; empty: none
  FigureOptions figure;    // give it a fixed range, or colours drift between frames
  VideoOptions video;
  // A side panel with the tau-gamma curve up to the frame and a dot at the
  // current point (paper Fig. 5a, 8a-11a), its axes fixed for the movie.
  bool stress_panel = false;
  StressPanelAxes panel;
  // Beside that, the shear band's widths and centre up to the frame
  // (render/band_history.hpp, from the particles), its axes fixed too.
  bool band_panel = false;
  BandPanelAxes band_axes;
};

class MovieSink : public solver::SnapshotSink {
 public:
  explicit MovieSink(MovieOptions options);
  ~MovieSink() override;
  void consume(const solver::Snapshot& snapshot) override;
  void close() override;
  long frames() const { return frames_; }

 private:
  struct Gl;
  void start_movie(const Figure& first);
  void write_table_row(const Figure& fig);
  std::string table_path() const;
  MovieOptions options_;
  std::unique_ptr<Gl> gl_;
  std::unique_ptr<VideoEncoder> video_;
  std::unique_ptr<std::ofstream> table_;  // the sidecar, while it is a .part
  std::vector<std::string> table_keys_;
  long frames_ = 0;
  Series history_;     // gamma [%] and tau [kPa] of the frames so far
  BandHistory bands_;  // the band of the frames so far that have one
  std::optional<analysis::BandWidth> previous_band_;
};

}  // namespace ovaldem::render
