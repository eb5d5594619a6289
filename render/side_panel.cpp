// SPDX-License-Identifier: MIT
#include "render/side_panel.hpp"

#include <algorithm>

namespace ovaldem::render {

int side_panel_width(int figure_height) { return std::max(200, (static_cast<int>(0.8 * figure_height) / 2) * 2); }

PlotOptions side_panel_options(const Image& figure, int figure_width, const std::string& title) {
  PlotOptions p;
  p.height = figure.height;
  p.width = side_panel_width(figure.height);
  p.font = std::max(12, figure_width / 55);  // the figure's text size
  p.x_label = "\xce\xb3 [%]";
  p.title = title;
  return p;
}

}  // namespace ovaldem::render
