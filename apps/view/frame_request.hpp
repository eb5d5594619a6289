// SPDX-License-Identifier: MIT
#pragma once
// What the page may ask the viewer for, parsed and validated from query
// parameters: known keys only, each at most once, numbers in range. A bad
// request throws BadRequest with a reason fit for a 400 answer.

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "render/figure.hpp"

namespace ovaldem::view {

struct BadRequest : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

using QueryParams = std::multimap<std::string, std::string>;

// Sizes a client may ask for [px].
constexpr int kMaxFrameSide = 8192;
constexpr int kMaxMovieWidth = 3840;

struct ViewOptions {
  render::FigureOptions figure;  // quantity, colormap, range, outline, arrows, zoom, centre
  bool panel = false;            // the stress-strain panel beside the frame
  bool band = false;             // the shear band's evolution beside that
  double window = 0.02;          // dux, drotation: the strain window (analysis/strain_window.hpp)
};

// /api/frame: a frame for the page, as large as fits a box (the viewport).
//   index, width, height, client; color, cmap, window, lo, hi, outline, arrows, panel, band, zoom, cx, cy
// /api/figure: a figure-quality PNG of a chosen width (as `ovaldem render`).
//   index, width, dpi; and the view keys
// /api/movie: every frame with one view, as a movie of a chosen width.
//   width, fps; and the view keys
struct FrameRequest {
  enum class Kind { kFrame, kFigure, kMovie };
  Kind kind = Kind::kFrame;
  std::size_t index = 0;
  int box_width = 0, box_height = 0;  // Frame
  // Frame: who asks, for coalescing (render_worker.hpp): the page's random
  // id (1 to 64 letters, digits, '-' or '_'); empty when not given.
  std::string client;
  int fps = 30;      // Movie
  ViewOptions view;  // figure.width: Figure and Movie
};

// `frames`: how many there are now (the index must be below it).
FrameRequest parse_frame_request(FrameRequest::Kind kind, const QueryParams& params, std::size_t frames);

}  // namespace ovaldem::view
