// SPDX-License-Identifier: MIT
#pragma once
// The displacement profile u_x(y) read back from a rendered frame: each
// pixel's value by inverting the colormap, pixels the map does not produce
// (background, outlines, arrows, text, plates) ignored, rows averaged and
// binned like the particle profile (analysis/shear_zone.hpp). A frame of
// the incremental u_x (dux, a share of the top plate's travel over the
// window) gives u_x over the window in metres, from the travel its metadata
// names; one of drotation gives the profile of |d theta d / dU| for the
// rotation width (analysis/shear_zone.hpp, (d)).

#include <optional>
#include <string>

#include "analysis/shear_zone.hpp"
#include "render/png_io.hpp"

namespace ovaldem::render {

// How to read a frame. From its PNG metadata (ovaldem's tEXt chunks), each
// field replaceable from the command line for frames without them.
struct FrameCalibration {
  std::string quantity, colormap;         // quantity: ux, dux or drotation
  double to_si = 1e-3;                    // a shown value times this: the profile's (u_x in mm: m)
  double range_lo = 0.0, range_hi = 0.0;  // in the shown unit (mm for u_x)
  double metres_per_pixel = 0.0;
  double origin_y = 0.0;  // world y of the top edge of row 0 [m]
  double plate_bottom = 0.0, plate_top = 0.0;
  double mean_diameter = 0.0;  // [m]; 0: unknown
  int x0 = 0, x1 = 0;          // columns of the cell
  // How far (RGB distance) a pixel may lie from the colormap and still be
  // read as data: a PNG holds the map's colours exactly (3: rounding); a
  // decoded H.264 frame does not (kVideoTolerance).
  double colour_tolerance = 3.0;
};

// The colour tolerance for decoded H.264 frames (yuv420p, crf 20), from the
// decoded error measured on the tiny case's 400 px movie against its own PNG
// frames (`movie --frames`): of the pixels the PNG reads as data, a
// tolerance of 3 keeps 30% in the movie's frame, 6 keeps 58%, 12 keeps 80%
// and 18 keeps 89%, while the pixels wrongly taken for data (outlines and
// background blended by the codec) grow from 0.00% of the frame to 0.01%,
// 0.05% and 0.22%, and the value error (rms) from 0.52% of the range to
// 0.64%, 0.82% and 0.96%. 12 balances the two. (At the demo's 1280 px: 79%,
// 89%, 95% and 97% kept, 0.00-0.09% wrongly taken.)
constexpr double kVideoTolerance = 12.0;

struct CalibrationOverrides {
  std::optional<std::string> colormap;
  std::optional<std::pair<double, double>> range;
  std::optional<double> metres_per_pixel, origin_y, mean_diameter;
};

// Throws std::runtime_error naming the file and the missing key, or when the
// frame is coloured by another quantity than ux, dux or drotation.
FrameCalibration calibrate(const PngFile& png, const std::string& path, const CalibrationOverrides& o);

// The rows' mean value (drotation: mean magnitude) in bins of about `bin` [m].
analysis::Profile frame_profile(const PngFile& png, const FrameCalibration& cal, double bin);

}  // namespace ovaldem::render
