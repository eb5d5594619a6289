// SPDX-License-Identifier: MIT
#pragma once
// A frame as movies and the viewer show it: the figure with, to its right,
// the stress-strain panel and then the band's panel, each where asked for.

#include "render/band_history.hpp"
#include "render/figure.hpp"
#include "render/stress_panel.hpp"

namespace ovaldem::render {

struct FramePanels {
  const Series* stress = nullptr;  // gamma [%], tau [kPa] up to the frame; null: no panel
  StressPanelAxes stress_axes;
  const BandHistory* bands = nullptr;  // null: no panel
  BandPanelAxes band_axes;
};

// `figure_width`: the figure's requested width (sets the panels' text).
Image compose_frame(const Image& figure, int figure_width, const FramePanels& panels);

}  // namespace ovaldem::render
