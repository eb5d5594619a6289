#include "render/movie_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "render/gl_context.hpp"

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

namespace {

// The figure with the stress panel to its right, the panel as tall as the
// figure and 0.8 times as wide (even width for the encoder).
Image with_panel(const Image& figure, const Series& history, const MovieOptions& o) {
  PlotOptions p;
  p.height = figure.height;
  p.width = (static_cast<int>(0.8 * figure.height) / 2) * 2;
  p.font = std::max(12, o.figure.width / 55);  // the figure's text size
  p.x_label = "\xce\xb3 [%]";
  p.y_label = "\xcf\x84 [kPa]";
  p.title = "stress-strain";
  p.x_axis = o.panel_gamma_percent;
  p.y_axis = o.panel_tau_kpa;
  p.current = std::pair{history.x.back(), history.y.back()};
  const Plot plot = draw_plot({history}, p);
  Image out(figure.width + plot.image.width, figure.height, {255, 255, 255});
  for (int y = 0; y < figure.height; ++y) {
    std::copy_n(figure.at(0, y), 3 * figure.width, out.at(0, y));
    std::copy_n(plot.image.at(0, y), 3 * plot.image.width, out.at(figure.width, y));
  }
  return out;
}

}  // namespace

void MovieSink::consume(const Snapshot& snapshot) {
  if (!gl_) gl_ = std::make_unique<Gl>();
  Figure fig = render_figure(gl_->renderer, snapshot, options_.figure);
  if (options_.stress_panel) {
    history_.x.push_back(100.0 * snapshot.gamma);
    history_.y.push_back(snapshot.tau / 1e3);
    fig.image = with_panel(fig.image, history_, options_);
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
