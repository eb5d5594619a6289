// SPDX-License-Identifier: MIT
#pragma once
// A movie (and/or PNG frames) re-rendered from a run's saved states, as
// `ovaldem movie` and Python's movie() make it.

#include <string>

namespace ovaldem::run {

struct MovieCommandOptions {
  std::string states_dir, out, frames_dir, color_by = "ux", colormap, range, title;  // colormap "": the quantity's
  double window = 0.02;  // dux, drotation: the strain window, each frame's start among the earlier states
  int width = 1280, fps = 30, crf = 20;
  bool arrows = false, stress_panel = false, band_panel = false, forces = false;
};
// The same without a word: the number of frames.
long make_movie(const MovieCommandOptions& options);

}  // namespace ovaldem::run
