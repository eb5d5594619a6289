// SPDX-License-Identifier: MIT
#include "render/frame_band.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "render/colormap.hpp"

namespace ovaldem::render {

FrameCalibration calibrate(const PngFile& png, const std::string& path, const CalibrationOverrides& o) {
  auto need = [&](const char* key) {
    const std::string v = metadata_value(png.text, key);
    if (v.empty())
      throw std::runtime_error(path + ": no '" + key +
                               "' in the PNG metadata (not an ovaldem frame?); give it on the command line");
    return v;
  };
  auto parse = [&](const char* key, const std::string& v) {
    try {
      return std::stod(v);
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": metadata '" + key + "' = '" + v + "' is not a number");
    }
  };
  auto number = [&](const char* key, const std::optional<double>& given) {
    return given ? *given : parse(key, need(key));
  };
  // Optional keys: their value when present and well-formed, else `fallback`.
  auto optional_number = [&](const char* key, double fallback) {
    const std::string v = metadata_value(png.text, key);
    return v.empty() ? fallback : parse(key, v);
  };
  FrameCalibration c;
  c.quantity = metadata_value(png.text, "Quantity");
  if (c.quantity.empty() && !(o.range && o.metres_per_pixel && o.origin_y)) need("Quantity");
  if (c.quantity.empty()) c.quantity = "ux";  // a frame without metadata, calibrated by hand
  if (c.quantity != "ux" && c.quantity != "dux" && c.quantity != "drotation")
    throw std::runtime_error(path + ": the frame is coloured by '" + c.quantity +
                             "'; the shear-zone width needs a frame coloured by ux, dux or drotation");
  c.to_si = c.quantity == "ux" ? 1e-3 : c.quantity == "dux" ? optional_number("WindowTopTravel", 1.0) : 1.0;
  c.colormap = o.colormap ? *o.colormap : need("Colormap");
  Colormap::named(c.colormap);  // validates the name
  c.range_lo = o.range ? o.range->first : number("RangeLow", std::nullopt);
  c.range_hi = o.range ? o.range->second : number("RangeHigh", std::nullopt);
  if (!(c.range_hi > c.range_lo)) throw std::runtime_error(path + ": the colour range is empty");
  c.metres_per_pixel = number("MetresPerPixel", o.metres_per_pixel);
  c.origin_y = number("OriginY", o.origin_y);
  if (!(c.metres_per_pixel > 0.0)) throw std::runtime_error(path + ": metres per pixel must be > 0");
  c.plate_top = optional_number("PlateTop", c.origin_y);
  c.plate_bottom = optional_number("PlateBottom", c.origin_y - png.image.height * c.metres_per_pixel);
  c.mean_diameter = o.mean_diameter ? *o.mean_diameter : optional_number("MeanDiameter", 0.0);
  // Damaged metadata must not ask for an absurd profile (the bins are a
  // fraction of a mean diameter: a million of them is no specimen of ours).
  if (!std::isfinite(c.plate_top) || !std::isfinite(c.plate_bottom) || !(c.plate_top > c.plate_bottom) ||
      !std::isfinite(c.origin_y) || !std::isfinite(c.metres_per_pixel))
    throw std::runtime_error(path + ": the plates or the origin are not plausible");
  if (c.mean_diameter > 0.0 && !(c.plate_top - c.plate_bottom < 1e5 * c.mean_diameter))
    throw std::runtime_error(path + ": the mean diameter is not plausible beside the specimen's height");
  c.x0 = 0;
  c.x1 = png.image.width;
  std::istringstream cell(metadata_value(png.text, "CellPixels"));
  int x0, y0, x1, y1;
  if (cell >> x0 >> y0 >> x1 >> y1) {
    c.x0 = x0;
    c.x1 = x1;
  }
  return c;
}

analysis::Profile frame_profile(const PngFile& png, const FrameCalibration& c, double bin) {
  if (!(bin > 0.0)) throw std::invalid_argument("profile bin must be > 0 m");
  const Colormap map = Colormap::named(c.colormap);
  const double height = c.plate_top - c.plate_bottom;
  const int n = std::max(1, static_cast<int>(std::floor(height / bin)));
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<long> count(static_cast<std::size_t>(n), 0);
  const bool magnitude = c.quantity == "drotation";
  for (int row = 0; row < png.image.height; ++row) {
    const double y = c.origin_y - (row + 0.5) * c.metres_per_pixel;
    if (y <= c.plate_bottom || y >= c.plate_top) continue;
    const int k = std::min(n - 1, static_cast<int>(std::floor((y - c.plate_bottom) / (height / n))));
    for (int x = std::max(0, c.x0); x < std::min(png.image.width, c.x1); ++x) {
      const std::optional<double> t = map.invert(png.image.pixel(x, row), c.colour_tolerance);
      if (!t) continue;
      const double v = (c.range_lo + *t * (c.range_hi - c.range_lo)) * c.to_si;
      sum[static_cast<std::size_t>(k)] += magnitude ? std::abs(v) : v;
      ++count[static_cast<std::size_t>(k)];
    }
  }
  analysis::Profile p;
  for (int k = 0; k < n; ++k)
    if (count[static_cast<std::size_t>(k)] > 0) {
      p.y.push_back(c.plate_bottom + (k + 0.5) * height / n);
      p.ux.push_back(sum[static_cast<std::size_t>(k)] / static_cast<double>(count[static_cast<std::size_t>(k)]));
    }
  return p;
}

}  // namespace ovaldem::render
