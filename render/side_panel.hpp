// SPDX-License-Identifier: MIT
#pragma once
// What the side panels beside a figure share (the stress-strain panel of
// render/stress_panel.hpp, the band's of render/band_history.hpp): a plot
// against gamma [%] as tall as the figure, in the figure's text size.

#include <string>

#include "render/image.hpp"
#include "render/plot.hpp"

namespace ovaldem::render {

// A panel's width beside a figure of this height (even, for encoders;
// 200 px at least).
int side_panel_width(int figure_height);
// The panel's plot options: as tall as the figure, side_panel_width() wide.
PlotOptions side_panel_options(const Image& figure, int figure_width, const std::string& title);
// Plots need 200 px of height.
constexpr int kMinSidePanelHeight = 200;

}  // namespace ovaldem::render
