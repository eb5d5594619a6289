// SPDX-License-Identifier: MIT
#include "render/band_history.hpp"

#include <algorithm>

#include "render/stress_panel.hpp"

namespace ovaldem::render {

BandHistory::BandHistory() {
  fwhm.label = "FWHM of du_x/dy";
  w10_90.label = "10-90% rise of u_x";
  erf.label = "erf fit w";
  centre.label = "centre above the bottom plate";
  // Fixed colours: the panel draws the centre first (its current dot).
  fwhm.colour = 0;
  w10_90.colour = 1;
  erf.colour = 2;
  centre.colour = 3;
}

void BandHistory::add(double x, const analysis::BandWidth& b, double plate_bottom, double d) {
  for (auto [series, v] : {std::pair{&fwhm, b.fwhm / d},
                           {&w10_90, b.w10_90 / d},
                           {&erf, b.erf / d},
                           {&centre, (b.centre - plate_bottom) / d}}) {
    series->x.push_back(x);
    series->y.push_back(v);
  }
}

double BandHistory::top() const {
  double t = 0.0;
  for (const Series* s : {&fwhm, &w10_90, &erf, &centre})
    for (const double v : s->y) t = std::max(t, v);
  return t;
}

Axis band_diameter_axis(double top) { return nice_axis(0.0, 1.45 * std::max(top, 1e-3)); }

BandPanelAxes band_axes(const std::optional<Axis>& gamma_percent, double top) {
  return {gamma_percent, band_diameter_axis(top)};
}

Plot draw_band_history(const BandHistory& h, PlotOptions p, bool current) {
  if (p.y_label.empty()) p.y_label = "[mean diameters]";
  if (!p.y_axis) p.y_axis = band_diameter_axis(h.top());
  // The current point is the last of series 0: put the centre first then.
  if (current && !h.empty()) {
    p.current = std::pair{h.centre.x.back(), h.centre.y.back()};
    return draw_plot({h.centre, h.fwhm, h.w10_90, h.erf}, p);
  }
  return draw_plot({h.fwhm, h.w10_90, h.erf, h.centre}, p);
}

Image with_band_panel(const Image& figure, int figure_width, const BandHistory& history, const BandPanelAxes& axes) {
  PlotOptions p = side_panel_options(figure, figure_width, "shear band");
  p.x_axis = axes.gamma_percent;
  p.y_axis = axes.diameters;
  return beside(figure, draw_band_history(history, p, !history.empty()).image);
}

}  // namespace ovaldem::render
