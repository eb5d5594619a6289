#pragma once
// The stress-strain side panel of movies and of the viewer: the tau-gamma
// curve up to the frame with a dot at the current point (paper Fig. 5a,
// 8a-11a), as tall as the figure and 0.8 times as wide, joined to its right.

#include <optional>
#include <string>

#include "render/image.hpp"
#include "render/plot.hpp"

namespace ovaldem::render {

struct StressPanelAxes {
  // Fixed axes keep the curve still from frame to frame; default: the data's.
  std::optional<Axis> gamma_percent, tau_kpa;
};

// Round axes over a whole history (and zero), for a panel that stays still.
StressPanelAxes stress_panel_axes(const Series& whole_history);

// `history` holds gamma [%] and tau [kPa] up to the current frame (its last
// point); `figure_width` is the figure's requested width (sets the text size).
// Throws std::invalid_argument for figures lower than kMinStressPanelHeight.
Image with_stress_panel(const Image& figure, int figure_width, const Series& history,
                        const StressPanelAxes& axes);

// The panel's width beside a figure of this height (even, for encoders;
// 200 px at least).
int stress_panel_width(int figure_height);
// A side panel's plot against gamma [%] (this one, and the band's of
// render/band_history.hpp): as tall as the figure, stress_panel_width()
// wide, in the figure's text size.
PlotOptions side_panel_options(const Image& figure, int figure_width, const std::string& title);
// Plots need 200 px of height.
constexpr int kMinStressPanelHeight = 200;

}  // namespace ovaldem::render
