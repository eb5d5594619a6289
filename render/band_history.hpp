// SPDX-License-Identifier: MIT
#pragma once
// The shear band's evolution: its three widths and its centre against the
// shear strain, in mean diameters (paper section 4.1 gives the widths at the
// end of the test; this is how they got there). One history serves
// `ovaldem band` on a movie or a states directory (--plot) and the viewer's
// side panel, so the three show the same curves.

#include <optional>

#include "analysis/shear_zone.hpp"
#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/side_panel.hpp"

namespace ovaldem::render {

struct BandHistory {
  Series fwhm, w10_90, erf, centre;  // x: gamma [%] (or frame number); y: [mean diameters]
  BandHistory();
  // A band measured at strain `x`: widths over `d`, its centre above `plate_bottom` [m].
  void add(double x, const analysis::BandWidth& b, double plate_bottom, double d);
  bool empty() const { return fwhm.x.empty(); }
  double top() const;  // the largest value of the four
};

// The four curves (a dot on the centre's last point when `current`); the y
// axis starts at zero and leaves room above for the legend unless given.
Plot draw_band_history(const BandHistory& h, PlotOptions p, bool current = false);

struct BandPanelAxes {
  // Fixed axes keep the curves still from frame to frame; default: the data's.
  std::optional<Axis> gamma_percent, diameters;
};
// The widths' axis: from zero to `top` [mean diameters] with room above the
// curves for the legend (the centre runs near the top).
Axis band_diameter_axis(double top);
// The panel's axes: the strain's as given, the widths' up to `top`.
BandPanelAxes band_axes(const std::optional<Axis>& gamma_percent, double top);

// The side panel of the viewer and of movies: the history up to the frame
// beside the figure, as tall as it and side_panel_width() wide. Throws
// std::invalid_argument for figures under 200 px, or an empty history
// without both axes (a movie's frames before the band have empty axes).
Image with_band_panel(const Image& figure, int figure_width, const BandHistory& history, const BandPanelAxes& axes);

}  // namespace ovaldem::render
