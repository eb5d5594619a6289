#include "render/movie_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "render/gl_context.hpp"
#include "render/stress_panel.hpp"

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

void MovieSink::consume(const Snapshot& snapshot) {
  if (!gl_) gl_ = std::make_unique<Gl>();
  Figure fig = render_figure(gl_->renderer, snapshot, options_.figure);
  if (options_.stress_panel) {
    history_.x.push_back(100.0 * snapshot.gamma);
    history_.y.push_back(snapshot.tau / 1e3);
    fig.image = with_stress_panel(fig.image, options_.figure.width, history_, options_.panel);
  }
  if (!options_.movie.empty()) {
    if (!video_) video_ = std::make_unique<VideoEncoder>(options_.movie, fig.image.width, fig.image.height, options_.video);
    video_->add(fig.image);
  }
  if (!options_.frames_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", frames_);
    write_png((std::filesystem::path(options_.frames_dir) / name).string(), fig.image, fig.metadata,
              options_.figure.dpi);
  }
  ++frames_;
}

void MovieSink::close() {
  if (video_) video_->finish();
}

}  // namespace ovaldem::render
