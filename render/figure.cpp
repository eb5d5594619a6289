// SPDX-License-Identifier: MIT
#include "render/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "analysis/shear_zone.hpp"
#include "render/colormap.hpp"
#include "render/draw.hpp"
#include "render/text.hpp"
#include "render/ticks.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::render {

namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kPlate{90, 90, 90};
constexpr Rgb kOutline{40, 40, 40};

std::string format(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

namespace {

// Where everything goes, in pixels (font size follows the width), and the
// world window the cell shows.
struct Layout {
  int font, left, right, top, bottom, plate_px;
  double y_lo, y_hi;  // the whole cell's height range [m]
  Window window;
  int cell_w, cell_h, width, height;
  double scale;  // px per metre
};

Layout layout(const solver::Snapshot& s, const FigureOptions& o) {
  if (o.width < 200 || o.width > EllipseRenderer::kMaxSize) {
    std::ostringstream msg;
    msg << "figure width " << o.width << " px is outside 200.." << EllipseRenderer::kMaxSize;
    throw std::invalid_argument(msg.str());
  }
  if (!(o.zoom >= 1.0 && o.zoom <= kMaxZoom)) {
    std::ostringstream msg;
    msg << "zoom " << o.zoom << " is outside 1.." << kMaxZoom;
    throw std::invalid_argument(msg.str());
  }
  if (o.centre && !(std::isfinite(o.centre->first) && std::isfinite(o.centre->second)))
    throw std::invalid_argument("zoom centre is not a finite point");
  if (s.size() == 0) throw std::invalid_argument("the snapshot has no elements");
  Layout l;
  l.font = std::max(12, o.width / 60);
  l.left = 2 * l.font;
  l.right = 7 * l.font;
  l.top = 3 * l.font;
  l.bottom = 3 * l.font;
  l.plate_px = std::max(3, l.font / 2);
  l.y_lo = s.y_bottom;
  l.y_hi = o.top ? *o.top : default_top(s);
  if (!(l.y_hi > l.y_lo)) throw std::invalid_argument("the figure's top is not above the bottom plate");
  l.cell_w = o.width - l.left - l.right;
  l.cell_h = static_cast<int>(std::ceil((l.y_hi - l.y_lo) * l.cell_w / s.width));
  l.width = o.width;
  l.height = l.top + l.plate_px + l.cell_h + l.plate_px + l.bottom;
  l.height += l.height % 2;  // even sizes suit video encoders
  if (l.height > EllipseRenderer::kMaxSize)
    throw std::invalid_argument("figure height " + std::to_string(l.height) + " px is above the limit");

  const double ww = s.width / o.zoom, wh = (l.y_hi - l.y_lo) / o.zoom;
  double cx = o.centre ? o.centre->first : 0.5 * s.width;
  double cy = o.centre ? o.centre->second : 0.5 * (l.y_lo + l.y_hi);
  cx = std::clamp(cx, 0.5 * ww, s.width - 0.5 * ww);
  cy = std::clamp(cy, l.y_lo + 0.5 * wh, l.y_hi - 0.5 * wh);
  l.window = {cx - 0.5 * ww, cx + 0.5 * ww, cy - 0.5 * wh, cy + 0.5 * wh};
  l.scale = l.cell_w / ww;
  return l;
}

}  // namespace

double default_top(const solver::Snapshot& s) {
  // Up to the top plate (the frame keeps its size through a shear), or the
  // highest element when there is none.
  if (s.has_top) return s.y_top;
  double top = s.y_bottom;
  for (std::size_t i = 0; i < s.size(); ++i) top = std::max(top, s.y[i] + s.a[i]);
  return top;
}

std::pair<int, int> figure_size(const solver::Snapshot& s, const FigureOptions& o) {
  const Layout l = layout(s, o);
  return {l.width, l.height};
}

namespace {

std::pair<double, double> range_of(const std::vector<double>& values, const Colormap& cmap) {
  if (values.empty()) return {-0.5, 0.5};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  std::pair<double, double> range{*lo, *hi};
  if (cmap.diverging()) {
    const double m = std::max(std::abs(range.first), std::abs(range.second));
    range = {-m, m};
  }
  if (range.second - range.first < 1e-12) range = {range.first - 0.5, range.first + 0.5};
  return range;
}

}  // namespace

double force_width(double fn, double cap, double px_per_diameter) {
  return kForceWidth * px_per_diameter * std::min(1.0, std::max(0.0, fn) / cap);
}

namespace {

double automatic_force_cap(const solver::Snapshot& s) {
  double sum = 0.0;
  int n = 0;
  for (const solver::Contact& c : s.network.contacts)
    if (c.j >= 0) {
      sum += c.fn;
      ++n;
    }
  return n > 0 && sum > 0.0 ? kForceCapOfMean * sum / n : 1.0;
}

std::string force_text(double newtons) {
  return newtons >= 1e3 ? format(newtons / 1e3) + " kN" : format(newtons) + " N";
}

}  // namespace

std::pair<double, double> automatic_range(const solver::Snapshot& s, Quantity q, const std::string& colormap) {
  if (info(q).fixed_range) return *info(q).fixed_range;
  return range_of(element_values(s, q), Colormap::named(colormap));
}

namespace {

// A figure being drawn: its layout, and world to pixel coordinates.
struct FigureFrame {
  const solver::Snapshot& s;
  const FigureOptions& o;
  Layout l;
  double X0, Y0;  // GL coordinates (origin bottom-left) of the window's lower-left corner

  FigureFrame(const solver::Snapshot& snap, const FigureOptions& opts)
      : s(snap), o(opts), l(layout(snap, opts)), X0(l.left), Y0(l.bottom + l.plate_px) {}
  // World (x, y) -> GL (X, Y).
  std::pair<double, double> to_gl(double x, double y) const {
    return {X0 + (x - l.window.x0) * l.scale, Y0 + (y - l.window.y0) * l.scale};
  }
  // Image rows run top-down: row = height - Y.
  int row(double Y) const { return static_cast<int>(std::lround(l.height - Y)); }
  // Where arrows and force chains are drawn: the cell, plates excluded.
  ClipBox cell_box() const { return {l.left, l.top, l.left + l.cell_w, l.height - l.bottom - l.plate_px}; }
};

// The elements and their periodic images inside the window, coloured.
std::vector<EllipseInstance> ellipse_instances(const FigureFrame& f, const std::vector<double>& values,
                                               std::pair<double, double> range, const Colormap& cmap) {
  const solver::Snapshot& s = f.s;
  const Window& w = f.l.window;
  const double scale = f.l.scale;
  std::vector<EllipseInstance> inst;
  inst.reserve(s.size() + s.size() / 8);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.y[i] + s.a[i] < w.y0 || s.y[i] - s.a[i] > w.y1) continue;  // outside the window
    const double t = (values[i] - range.first) / (range.second - range.first);
    const Rgb c = cmap.at(t);
    for (double shift : {0.0, -s.width, s.width}) {  // the element and its periodic images
      const double x = s.x[i] + shift;
      if (x + s.a[i] < w.x0 || x - s.a[i] > w.x1) continue;
      const auto [gx, gy] = f.to_gl(x, s.y[i]);
      inst.push_back({static_cast<float>(gx), static_cast<float>(gy), static_cast<float>(s.a[i] * scale),
                      static_cast<float>(s.b[i] * scale), static_cast<float>(std::cos(s.theta[i])),
                      static_cast<float>(std::sin(s.theta[i])), c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f});
    }
  }
  return inst;
}

// A plate is drawn where the window reaches it (within half a pixel).
void draw_plates(const FigureFrame& f, Image& img) {
  const solver::Snapshot& s = f.s;
  const Window& w = f.l.window;
  const double scale = f.l.scale;
  const int left = f.l.left, cell_w = f.l.cell_w, plate_px = f.l.plate_px;
  if (w.y0 - s.y_bottom < 0.5 / scale) {
    const double Yb = f.to_gl(0.0, s.y_bottom).second;
    img.fill_rect(left, f.row(Yb), left + cell_w, f.row(Yb - plate_px), kPlate);
  }
  if (s.has_top && s.y_top - w.y1 < 0.5 / scale) {
    const double Yt = f.to_gl(0.0, s.y_top).second;
    img.fill_rect(left, f.row(Yt + plate_px), left + cell_w, f.row(Yt), kPlate);
  }
}

// Force chains (with options.forces); returns the force drawn at full width.
double draw_force_chains(const FigureFrame& f, Image& img, double px_per_diameter) {
  const solver::Snapshot& s = f.s;
  const FigureOptions& o = f.o;
  const int left = f.l.left, cell_w = f.l.cell_w, height = f.l.height;
  if (s.network.fx.size() != s.size())
    throw std::invalid_argument("force chains need the contact forces, and this snapshot has none");
  const double force_cap = o.force_cap ? *o.force_cap : automatic_force_cap(s);
  if (!(force_cap > 0.0)) throw std::invalid_argument("the force cap must be > 0 N");
  // Each segment with its periodic copies, clipped to the cell: a contact
  // across the boundary shows on both sides.
  const ClipBox box = f.cell_box();
  for (const solver::Contact& c : s.network.contacts) {
    const double w_px = force_width(c.fn, force_cap, px_per_diameter);
    if (w_px <= 0.0) continue;
    const auto i = static_cast<std::size_t>(c.i);
    for (double shift : {0.0, -s.width, s.width}) {
      const auto [x0, y0] = f.to_gl(s.x[i] + shift, s.y[i]);
      const auto [x1, y1] = f.to_gl(c.jx + shift, c.jy);
      if (std::max(x0, x1) + w_px < left || std::min(x0, x1) - w_px > left + cell_w) continue;
      draw_line(img, x0, height - y0, x1, height - y1, w_px, kInk, box);
    }
  }
  return force_cap;
}

// Displacement arrows (paper Fig. 6), from the reference position.
void draw_arrows(const FigureFrame& f, Image& img) {
  const solver::Snapshot& s = f.s;
  const Window& w = f.l.window;
  const double scale = f.l.scale, Y0 = f.Y0;
  const int left = f.l.left, cell_w = f.l.cell_w, height = f.l.height, font = f.l.font;
  // From the reference position to the current one; an arrow that leaves
  // the periodic cell is drawn again one or more cell widths over, and
  // every copy is clipped to the window.
  const double cell_px = s.width * scale;
  const ClipBox box = f.cell_box();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto [x1, y1] = f.to_gl(s.x[i], s.y[i]);
    const double x0 = x1 - s.ux[i] * scale, y0 = y1 - s.uy[i] * scale;
    if (std::max(y0, y1) < Y0 || std::min(y0, y1) > Y0 + (w.y1 - w.y0) * scale) continue;
    const int copies = static_cast<int>(std::ceil(std::abs(s.ux[i]) / s.width)) + 1;
    for (int k = -copies; k <= copies; ++k) {
      const double shift = k * cell_px;
      if (std::max(x0, x1) + shift < left || std::min(x0, x1) + shift > left + cell_w) continue;
      draw_arrow(img, x0 + shift, height - y0, x1 + shift, height - y1, std::max(1.0, font / 12.0), kInk, box);
    }
  }
}

// The case, gamma, step and time (and the window of an increment, the
// zoom), on one line; in a narrow figure (a study's point beside another)
// the time and then the step give way, so that what is drawn is neither cut
// off at the figure's edge nor run into the colorbar's label.
void draw_title(const FigureFrame& f, Image& img, const QuantityInfo& qi, TextRenderer& text) {
  const solver::Snapshot& s = f.s;
  const FigureOptions& o = f.o;
  const int left = f.l.left, font = f.l.font;
  // gamma to two decimals of a percent, with a true minus sign and no "-0.00".
  char gamma[32];
  std::snprintf(gamma, sizeof gamma, "%.2f", std::abs(100.0 * s.gamma));
  const bool negative = s.gamma < 0.0 && std::string(gamma) != "0.00";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s   \xce\xb3 = %s%s%%", s.case_name.c_str(), negative ? "\xe2\x88\x92" : "", gamma);
  const std::string head = buf;
  std::string tail;
  if (s.window && qi.window) {  // what the increment spans
    std::snprintf(buf, sizeof buf, "   over \xce\xb3 %.1f\xe2\x80\x93%.1f%%", 100.0 * s.window->gamma0,
                  100.0 * s.gamma);
    tail += buf;
  }
  if (o.zoom > 1.0) tail += "   zoom \xc3\x97" + format(o.zoom);
  std::snprintf(buf, sizeof buf, "   step %ld", s.step);
  const std::string step = buf;
  std::snprintf(buf, sizeof buf, "   t = %.4f s", s.time);
  const std::string time = buf;
  // Up to the colorbar's label, which stands at the right end a little lower.
  const int room = o.width - font / 2 - text.measure(qi.short_label) - font - left;
  std::string heading = head + step + time + tail;
  if (text.measure(heading) > room) heading = head + step + tail;
  if (text.measure(heading) > room) heading = head + tail;
  text.draw(img, left, static_cast<int>(1.9 * font), heading, kInk);
}

// The colorbar beside the cell, with round ticks, and the quantity's label.
void draw_colorbar(const FigureFrame& f, Image& img, const Colormap& cmap, std::pair<double, double> range,
                   const QuantityInfo& qi, TextRenderer& text) {
  const FigureOptions& o = f.o;
  const int left = f.l.left, cell_w = f.l.cell_w, font = f.l.font, top = f.l.top, plate_px = f.l.plate_px;
  const int height = f.l.height, bottom = f.l.bottom;
  const int bar_x0 = left + cell_w + font, bar_x1 = bar_x0 + font;
  const int bar_top = top + plate_px, bar_bottom = height - bottom - plate_px;
  for (int y = bar_top; y < bar_bottom; ++y) {
    const double t = 1.0 - (y - bar_top + 0.5) / (bar_bottom - bar_top);
    img.fill_rect(bar_x0, y, bar_x1, y + 1, cmap.at(t));
  }
  const double step = tick_step(range.first, range.second, 5);
  for (double v = std::ceil(range.first / step - 1e-9) * step; v <= range.second + 1e-9 * step; v += step) {
    const double t = (v - range.first) / (range.second - range.first);
    const int y = bar_bottom - static_cast<int>(std::lround(t * (bar_bottom - bar_top)));
    img.fill_rect(bar_x1, y, bar_x1 + font / 3, y + std::max(1, font / 12), kInk);
    // A space after the tick mark, so that a minus sign is not read as part of it.
    text.draw(img, bar_x1 + font / 3 + font / 3, y + font / 3, tick_label(v, step), kInk);
  }
  text.draw(img, o.width - font / 2, top - font / 3, qi.short_label, kInk, TextRenderer::Align::kRight);
}

// The scale bar, and the force chains' legend beside it (the cap and half
// of it).
void draw_scale_bar(const FigureFrame& f, Image& img, double force_cap, double px_per_diameter, TextRenderer& text) {
  const Window& w = f.l.window;
  const double scale = f.l.scale;
  const int left = f.l.left, height = f.l.height, bottom = f.l.bottom, font = f.l.font;
  // Scale bar: a round length near a fifth of the cell.
  const double bar_m = tick_step(0.0, (w.x1 - w.x0) / 5.0, 1);
  const int sb_x0 = left, sb_x1 = left + static_cast<int>(std::lround(bar_m * scale));
  const int sb_y = height - bottom + font;
  img.fill_rect(sb_x0, sb_y, sb_x1, sb_y + std::max(2, font / 5), kInk);
  const int sb_end =
      sb_x1 + font / 2 + text.draw(img, sb_x1 + font / 2, sb_y + font / 2, format(bar_m * 1e3) + " mm", kInk);

  if (!f.o.forces) return;  // the force chains' legend
  int x = sb_end + 2 * font;
  x += text.draw(img, x, sb_y + font / 2, "normal force", kInk) + font;
  const int sample = 2 * font;
  for (const double force : {force_cap, 0.5 * force_cap}) {
    const double y = sb_y + font / 8.0, half = 0.5 * force_width(force, force_cap, px_per_diameter);
    draw_line(img, x + half, y, x + sample - half, y, 2 * half, kInk);
    x += sample + font / 2;
    x += text.draw(img, x, sb_y + font / 2, (force == force_cap ? "\xe2\x89\xa5 " : "") + force_text(force), kInk) +
         font;
  }
}

Metadata figure_metadata(const FigureFrame& f, const QuantityInfo& qi, const Colormap& cmap,
                         std::pair<double, double> range, double force_cap) {
  const solver::Snapshot& s = f.s;
  const FigureOptions& o = f.o;
  const Layout& l = f.l;
  const Window& w = l.window;
  const double scale = l.scale, Y0 = f.Y0;
  const int left = l.left, cell_w = l.cell_w, height = l.height;
  const double mpp = 1.0 / scale;
  Metadata m = {
      {"Software", solver::software_name()},
      {"Case", s.case_name},
      {"Step", std::to_string(s.step)},
      {"Time", exact(s.time)},
      {"Gamma", exact(s.gamma)},
      {"Quantity", qi.key},
      {"QuantityLabel", qi.label},
      {"Colormap", cmap.name()},
      {"RangeLow", exact(range.first)},
      {"RangeHigh", exact(range.second)},
      {"MetresPerPixel", exact(mpp)},
      // World coordinates of the top-left corner of pixel (0, 0); x grows to
      // the right, y grows upwards (rows run down).
      {"OriginX", exact(w.x0 - left * mpp)},
      {"OriginY", exact(w.y0 + (height - Y0) * mpp)},
      {"CellPixels", std::to_string(left) + " " + std::to_string(f.row(Y0 + (w.y1 - w.y0) * scale)) + " " +
                         std::to_string(left + cell_w) + " " + std::to_string(f.row(Y0))},
      {"PlateBottom", exact(s.y_bottom)},
      {"MeanDiameter", exact(analysis::mean_diameter(s))},
      {"PlateTop", exact(s.has_top ? s.y_top : l.y_hi)},
      // The world window shown [m]: x0 x1 y0 y1 (the whole cell unless zoomed).
      {"Window", exact(w.x0) + " " + exact(w.x1) + " " + exact(w.y0) + " " + exact(w.y1)},
  };
  if (o.forces) m.push_back({"ForceCap", exact(force_cap)});
  if (s.window) {  // an incremental field: the states its window spans
    const solver::StrainWindow& win = *s.window;
    m.push_back({"WindowStrain", exact(win.strain)});
    m.push_back({"WindowStartState", win.start_name});
    m.push_back({"WindowStartStep", std::to_string(win.step0)});
    m.push_back({"WindowStartGamma", exact(win.gamma0)});
    m.push_back({"WindowEndState", win.end_name});
    m.push_back({"WindowTopTravel", exact(win.top_dx)});
  }
  return m;
}

}  // namespace

Figure render_figure(const EllipseRenderer& renderer, const solver::Snapshot& s, const FigureOptions& o) {
  const FigureFrame f(s, o);
  const Layout& l = f.l;
  const Colormap cmap = Colormap::named(o.colormap);
  const QuantityInfo qi = info(o.quantity);
  const std::vector<double> values = element_values(s, o.quantity);
  const std::pair<double, double> range = o.range          ? *o.range
                                          : qi.fixed_range ? *qi.fixed_range
                                                           : range_of(values, cmap);
  if (!(range.second > range.first)) throw std::invalid_argument("colour range needs LO < HI");

  const PixelRect clip{l.left, l.bottom, l.left + l.cell_w, l.height - l.top};
  const float outline = o.outline ? std::max(1.0f, static_cast<float>(o.width) / 1600.0f) : 0.0f;
  Image img =
      renderer.draw(o.width, l.height, kBackground, ellipse_instances(f, values, range, cmap), clip, outline, kOutline);
  draw_plates(f, img);
  const double px_per_diameter = analysis::mean_diameter(s) * l.scale;
  const double force_cap = o.forces ? draw_force_chains(f, img, px_per_diameter) : 0.0;
  if (o.arrows && s.has_reference) draw_arrows(f, img);
  TextRenderer& text = TextRenderer::cached(l.font);
  draw_title(f, img, qi, text);
  draw_colorbar(f, img, cmap, range, qi, text);
  draw_scale_bar(f, img, force_cap, px_per_diameter, text);

  Figure fig;
  fig.image = std::move(img);
  fig.range = range;
  fig.force_cap = force_cap;
  fig.window = l.window;
  fig.metadata = figure_metadata(f, qi, cmap, range, force_cap);
  return fig;
}

}  // namespace ovaldem::render
