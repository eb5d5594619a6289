#pragma once
// The displacement profile u_x(y) read back from a rendered frame: each
// pixel's value by inverting the colormap, pixels the map does not produce
// (background, outlines, arrows, text, plates) ignored, rows averaged and
// binned like the particle profile (solver/shear_zone.hpp).

#include <optional>
#include <string>

#include "render/png_io.hpp"
#include "solver/shear_zone.hpp"

namespace ovaldem::render {

// How to read a frame. From its PNG metadata (ovaldem's tEXt chunks), each
// field replaceable from the command line for frames without them.
struct FrameCalibration {
  std::string quantity, colormap;
  double range_lo = 0.0, range_hi = 0.0;  // in the shown unit (mm for u_x)
  double metres_per_pixel = 0.0;
  double origin_y = 0.0;                  // world y of the top edge of row 0 [m]
  double plate_bottom = 0.0, plate_top = 0.0;
  double mean_diameter = 0.0;             // [m]; 0: unknown
  int x0 = 0, x1 = 0;                     // columns of the cell
};

struct CalibrationOverrides {
  std::optional<std::string> colormap;
  std::optional<std::pair<double, double>> range;
  std::optional<double> metres_per_pixel, origin_y, mean_diameter;
};

// Throws std::runtime_error naming the file and the missing key, or when the
// frame is coloured by another quantity than u_x.
FrameCalibration calibrate(const PngFile& png, const std::string& path, const CalibrationOverrides& o);

Profile frame_profile(const PngFile& png, const FrameCalibration& cal, double bin);

}  // namespace ovaldem::render
