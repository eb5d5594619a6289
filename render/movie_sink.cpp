// SPDX-License-Identifier: MIT
#include "render/movie_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "render/compose_frame.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::render {

struct MovieSink::Gl {
  GlContext context;
  EllipseRenderer renderer{context};
};

MovieSink::MovieSink(MovieOptions options) : options_(std::move(options)) {
  if (!options_.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_dir, ec);
    if (!std::filesystem::is_directory(options_.frames_dir))
      throw std::runtime_error("cannot create the frames directory " + options_.frames_dir);
  }
}

MovieSink::~MovieSink() = default;

void MovieSink::consume(const solver::Snapshot& snapshot) {
  if (!gl_) gl_ = std::make_unique<Gl>();
  Figure fig = render_figure(gl_->renderer, snapshot, options_.figure);
  if (options_.stress_panel) {
    history_.x.push_back(100.0 * snapshot.gamma);
    history_.y.push_back(snapshot.tau / 1e3);
  }
  if (options_.band_panel) {
    // Tracked from frame to frame (measure_band: two bands of near-equal slope).
    if (const std::optional<analysis::BandWidth> b =
            analysis::snapshot_band(snapshot, 1.0, previous_band_ ? &*previous_band_ : nullptr)) {
      bands_.add(100.0 * snapshot.gamma, *b, snapshot.y_bottom, analysis::mean_diameter(snapshot));
      previous_band_ = b;
    }
  }
  fig.image = compose_frame(fig.image, options_.figure.width,
                            {options_.stress_panel ? &history_ : nullptr, options_.panel,
                             options_.band_panel ? &bands_ : nullptr, options_.band_axes});
  if (!options_.movie.empty()) {
    if (!video_) start_movie(fig);
    video_->add(fig.image);
    write_table_row(fig);
  }
  if (!options_.frames_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", frames_);
    write_png((std::filesystem::path(options_.frames_dir) / name).string(), fig.image, fig.metadata,
              options_.figure.dpi);
  }
  ++frames_;
}

void MovieSink::start_movie(const Figure& first) {
  VideoOptions video = options_.video;
  for (const auto& [key, value] : first.metadata)
    if (key != "Step" && key != "Time" && key != "Gamma") video.tags.emplace_back(key, value);
  video.tags.emplace_back("FramesTable", std::filesystem::path(table_path()).filename().string());
  video_ = std::make_unique<VideoEncoder>(options_.movie, first.image.width, first.image.height, video);
  const std::string part = table_path() + ".part";
  table_ = std::make_unique<std::ofstream>(part, std::ios::binary | std::ios::trunc);
  if (!*table_) throw std::runtime_error(solver::write_error(part));
  *table_ << "frame";
  for (const auto& [key, value] : first.metadata) {
    table_keys_.push_back(key);
    *table_ << ',' << key;
  }
  *table_ << '\n';
}

void MovieSink::write_table_row(const Figure& fig) {
  *table_ << frames_;
  for (const std::string& key : table_keys_) {
    *table_ << ',' << solver::csv_field(metadata_value(fig.metadata, key));  // labels may hold commas
  }
  *table_ << '\n';
  table_->flush();  // a row per frame on disk, as the fragmented movie keeps its frames
  if (!*table_) throw std::runtime_error(solver::write_error(table_path() + ".part"));
}

std::string MovieSink::table_path() const { return options_.movie + ".frames.csv"; }

void MovieSink::close() {
  if (!video_) return;
  video_->finish();
  table_->close();
  if (!*table_) throw std::runtime_error(solver::write_error(table_path() + ".part"));
  std::filesystem::rename(table_path() + ".part", table_path());
}

}  // namespace ovaldem::render
