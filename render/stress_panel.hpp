// SPDX-License-Identifier: MIT
#pragma once
// The stress-strain side panel of movies and of the viewer: the tau-gamma
// curve up to the frame with a dot at the current point (paper Fig. 5a,
// 8a-11a), as tall as the figure and 0.8 times as wide, joined to its right.

#include <optional>
#include <string>

#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/side_panel.hpp"

namespace ovaldem::render {

struct StressPanelAxes {
  // Fixed axes keep the curve still from frame to frame; default: the data's.
  std::optional<Axis> gamma_percent, tau_kpa;
};

// Round axes over a whole history (and zero), for a panel that stays still.
StressPanelAxes stress_panel_axes(const Series& whole_history);

// `history` holds gamma [%] and tau [kPa] up to the current frame (its last
// point); `figure_width` is the figure's requested width (sets the text size).
// Throws std::invalid_argument for figures lower than kMinSidePanelHeight.
Image with_stress_panel(const Image& figure, int figure_width, const Series& history, const StressPanelAxes& axes);

}  // namespace ovaldem::render
