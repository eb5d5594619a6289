// SPDX-License-Identifier: MIT
#include "render/stress_panel.hpp"

#include <algorithm>

#include "render/ticks.hpp"

namespace ovaldem::render {

StressPanelAxes stress_panel_axes(const Series& h) {
  if (h.x.empty()) return {};
  const auto [g_lo, g_hi] = std::minmax_element(h.x.begin(), h.x.end());
  const auto [t_lo, t_hi] = std::minmax_element(h.y.begin(), h.y.end());
  return {nice_axis(std::min(0.0, *g_lo), std::max(*g_hi, 1e-3)),
          nice_axis(std::min(0.0, *t_lo), std::max(*t_hi, 1e-3))};
}

Image with_stress_panel(const Image& figure, int figure_width, const Series& history, const StressPanelAxes& axes) {
  PlotOptions p = side_panel_options(figure, figure_width, "stress-strain");
  p.y_label = "\xcf\x84 [kPa]";
  p.x_axis = axes.gamma_percent;
  p.y_axis = axes.tau_kpa;
  p.current = std::pair{history.x.back(), history.y.back()};
  return beside(figure, draw_plot({history}, p).image);
}

}  // namespace ovaldem::render
