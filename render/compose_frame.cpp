// SPDX-License-Identifier: MIT
#include "render/compose_frame.hpp"

namespace ovaldem::render {

Image compose_frame(const Image& figure, int figure_width, const FramePanels& panels) {
  Image out = figure;
  if (panels.stress) out = with_stress_panel(out, figure_width, *panels.stress, panels.stress_axes);
  if (panels.bands) out = with_band_panel(out, figure_width, *panels.bands, panels.band_axes);
  return out;
}

}  // namespace ovaldem::render
