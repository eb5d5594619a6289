// SPDX-License-Identifier: MIT
#include "render/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "render/draw.hpp"
#include "render/text.hpp"
#include "render/ticks.hpp"

namespace ovaldem::render {

namespace {

constexpr Rgb kGrid{225, 225, 225};

}  // namespace

Rgb series_colour(std::size_t k) {
  static const Rgb palette[] = {{0, 114, 178},   {213, 94, 0},   {0, 158, 115},
                                {204, 121, 167}, {86, 180, 233}, {230, 159, 0}};
  return palette[k % (sizeof palette / sizeof palette[0])];
}

namespace {

// A plot being drawn, and its drawing phases.
struct PlotCanvas {
  Plot& p;
  const PlotOptions& o;
  TextRenderer& text;
  int font;
  double line_w;
  Image& img;

  void draw_ticks() const;
  void draw_series(const std::vector<Series>& series) const;
  void draw_markers(const std::vector<Marker>& markers) const;
  void draw_frame() const;
  void draw_legend(const std::vector<Series>& series) const;
};

// A log axis plots log10 x (what is not positive is left out).
std::vector<Series> logged_series(const std::vector<Series>& given) {
  std::vector<Series> logged = given;
  for (Series& s : logged)
    for (std::vector<double>* xs : {&s.x, &s.x_lo, &s.x_hi})
      for (double& x : *xs) x = x > 0.0 ? std::log10(x) : std::numeric_limits<double>::quiet_NaN();
  return logged;
}

// The data's extent {x0, x1, y0, y1}, spreads and markers included
// (infinite where there is none).
std::array<double, 4> data_extent(const std::vector<Series>& series, const std::vector<Marker>& markers) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x0 = std::min(x0, k < s.x_lo.size() && std::isfinite(s.x_lo[k]) ? s.x_lo[k] : s.x[k]);
      x1 = std::max(x1, k < s.x_hi.size() && std::isfinite(s.x_hi[k]) ? s.x_hi[k] : s.x[k]);
      y0 = std::min(y0, k < s.y_lo.size() ? s.y_lo[k] : s.y[k]);
      y1 = std::max(y1, k < s.y_hi.size() ? s.y_hi[k] : s.y[k]);
    }
  for (const Marker& m : markers) {  // markers lie inside the axes too
    x0 = std::min(x0, m.x);
    x1 = std::max(x1, m.x);
    y0 = std::min(y0, m.y);
    y1 = std::max(y1, m.y);
  }
  return {x0, x1, y0, y1};
}

void PlotCanvas::draw_ticks() const {
  // Ticks at the multiples of the step inside the axis (its ends need not be one).
  auto first_tick = [](const Axis& a) { return std::ceil(a.lo / a.step - 1e-9) * a.step; };
  for (double v = first_tick(p.x); v <= p.x.hi + 1e-9 * p.x.step; v += p.x.step) {
    const double px = p.pixel(v, 0).first;
    if (o.grid) draw_line(img, px, p.top, px, p.bottom, 1.0, kGrid);
    draw_line(img, px, p.bottom, px, p.bottom + font / 3.0, line_w, kInk);
    // Centred under its tick, but kept inside the image (a long label at
    // the axis' right end, 1e+10, would be cut).
    const std::string label = o.log_x ? tick_label(std::pow(10.0, std::round(v)), 1.0) : tick_label(v, p.x.step);
    const double half = 0.5 * text.measure(label) + 2.0;
    text.draw(img, static_cast<int>(std::clamp(px, half, o.width - half)), static_cast<int>(p.bottom + 1.4 * font),
              label, kInk, TextRenderer::Align::kCentre);
    for (int m = 2; o.log_x && m <= 9 && v + std::log10(m) < p.x.hi; ++m) {  // minor ticks
      const double mx = p.pixel(v + std::log10(m), 0).first;
      draw_line(img, mx, p.bottom, mx, p.bottom + font / 5.0, line_w, kInk);
      // Labelled at 2 and 5 where the axis spans two decades or less.
      if ((m == 2 || m == 5) && p.x.hi - p.x.lo <= 2.0 + 1e-9)
        text.draw(img, static_cast<int>(mx), static_cast<int>(p.bottom + 1.4 * font),
                  tick_label(m * std::pow(10.0, std::round(v)), 1.0), kInk, TextRenderer::Align::kCentre);
    }
  }
  for (double v = first_tick(p.y); v <= p.y.hi + 1e-9 * p.y.step; v += p.y.step) {
    const double py = p.pixel(0, v).second;
    if (o.grid) draw_line(img, p.left, py, p.right, py, 1.0, kGrid);
    draw_line(img, p.left - font / 3.0, py, p.left, py, line_w, kInk);
    text.draw(img, static_cast<int>(p.left - 0.6 * font), static_cast<int>(py + font / 3.0), tick_label(v, p.y.step),
              kInk, TextRenderer::Align::kRight);
  }
  // Zero lines where they fall inside (stress paths cross tau = 0).
  if (p.y.lo < 0.0 && p.y.hi > 0.0)
    draw_line(img, p.left, p.pixel(0, 0).second, p.right, p.pixel(0, 0).second, 1.0, {160, 160, 160});
  if (!o.log_x && p.x.lo < 0.0 && p.x.hi > 0.0)
    draw_line(img, p.pixel(0, 0).first, p.top, p.pixel(0, 0).first, p.bottom, 1.0, {160, 160, 160});
}

void PlotCanvas::draw_series(const std::vector<Series>& series) const {
  // Curves, clipped to the plot area by construction of the axes; spreads
  // as bars with caps; dots.
  const ClipBox area{static_cast<int>(p.left), 0, static_cast<int>(p.right) + 1, img.height};
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    Rgb colour = series_colour(s.colour >= 0 ? static_cast<std::size_t>(s.colour) : k);
    if (s.faint)  // two fifths of the way from white
      for (std::uint8_t& c : colour) c = static_cast<std::uint8_t>(255 - (255 - c) * 2 / 5);
    for (std::size_t i = 1; s.line && i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i - 1] + s.y[i - 1] + s.x[i] + s.y[i])) continue;
      const auto [ax, ay] = p.pixel(s.x[i - 1], s.y[i - 1]);
      const auto [bx, by] = p.pixel(s.x[i], s.y[i]);
      draw_line(img, ax, ay, bx, by, line_w, colour, area);
    }
    // A spread bar from (ax, ay) to (bx, by) with caps across it.
    auto bar = [&](double ax, double ay, double bx, double by) {
      const double len = std::hypot(bx - ax, by - ay), cap = 0.35 * font;
      const double cx = (ay - by) / len * cap, cy = (bx - ax) / len * cap;
      draw_line(img, ax, ay, bx, by, line_w, colour, area);
      draw_line(img, ax - cx, ay - cy, ax + cx, ay + cy, line_w, colour, area);
      draw_line(img, bx - cx, by - cy, bx + cx, by + cy, line_w, colour, area);
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y_lo.size() && i < s.y_hi.size(); ++i) {
      if (!std::isfinite(s.x[i] + s.y_lo[i] + s.y_hi[i]) || s.y_lo[i] == s.y_hi[i]) continue;
      const auto [ax, ay] = p.pixel(s.x[i], s.y_lo[i]);
      const auto [bx, by] = p.pixel(s.x[i], s.y_hi[i]);
      bar(ax, ay, bx, by);
    }
    for (std::size_t i = 0; i < s.y.size() && i < s.x_lo.size() && i < s.x_hi.size(); ++i) {
      if (!std::isfinite(s.y[i] + s.x_lo[i] + s.x_hi[i]) || s.x_lo[i] == s.x_hi[i]) continue;
      const auto [ax, ay] = p.pixel(s.x_lo[i], s.y[i]);
      const auto [bx, by] = p.pixel(s.x_hi[i], s.y[i]);
      bar(ax, ay, bx, by);
    }
    const double r = s.dot > 0.0 ? s.dot * line_w : s.x.size() == 1 ? 2.0 * line_w : 0.0;
    for (std::size_t i = 0; r > 0.0 && i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i] + s.y[i])) continue;
      const auto [ax, ay] = p.pixel(s.x[i], s.y[i]);
      draw_dot(img, ax, ay, r, colour);
    }
  }
}

void PlotCanvas::draw_markers(const std::vector<Marker>& markers) const {
  // Marker labels: beside their dot, in the first of eight places (then
  // farther out) that overlaps no label placed before and stays in the
  // plot area; where none is free, the least crowded one.
  for (const Marker& m : markers) {
    const auto [mx, my] = p.pixel(m.x, m.y);
    draw_dot(img, mx, my, 2.2 * line_w, kInk);
    if (!std::isfinite(mx + my)) continue;
    const double w = text.measure(m.label), h = 0.8 * font, gap = 0.4 * font;
    LabelBox best{};
    int best_hits = -1;
    for (int ring = 1; ring <= 3 && best_hits != 0; ++ring)
      for (const auto& [dx, dy] : {std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, -1}, std::pair{-1, 1},
                                   std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        const double d = gap + (ring - 1) * 0.9 * font;
        const double cx = mx + dx * (d + 0.5 * w), cy = my + dy * (d + 0.5 * h);
        const LabelBox b{cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h};
        if (b.x0 < p.left || b.x1 > p.right || b.y0 < p.top || b.y1 > p.bottom) continue;
        int hits = 0;
        for (const LabelBox& other : p.marker_labels) hits += b.overlaps(other);
        if (best_hits < 0 || hits < best_hits) {
          best = b;
          best_hits = hits;
        }
        if (hits == 0) break;
      }
    if (best_hits < 0) best = {mx + gap, my - gap - h, mx + gap + w, my - gap};  // no room inside at all
    p.marker_labels.push_back(best);
    text.draw(img, static_cast<int>(std::lround(best.x0)), static_cast<int>(std::lround(best.y1)), m.label, kInk);
  }
}

void PlotCanvas::draw_frame() const {
  // Frame, labels, title.
  draw_line(img, p.left, p.bottom, p.right, p.bottom, line_w, kInk);
  draw_line(img, p.left, p.top, p.left, p.bottom, line_w, kInk);
  text.draw(img, static_cast<int>(0.5 * (p.left + p.right)), static_cast<int>(o.height - 0.9 * font), o.x_label, kInk,
            TextRenderer::Align::kCentre);
  text.draw(img, static_cast<int>(0.3 * font), static_cast<int>(p.top - 0.8 * font), o.y_label, kInk);
  text.draw(img, o.width / 2, static_cast<int>(1.3 * font), o.title, kInk, TextRenderer::Align::kCentre);
}

void PlotCanvas::draw_legend(const std::vector<Series>& series) const {
  // The legend in the corner of the plot area that the fewest data cover:
  // points, and the lines between them (sampled), which a legend hides too.
  int rows = 0, label_w = 0;
  for (const Series& sr : series)
    if (!sr.label.empty()) {
      ++rows;
      label_w = std::max(label_w, text.measure(sr.label));
    }
  if (rows > 0) {
    const double box_w = 4.6 * font + label_w, box_h = 1.4 * font * rows + 0.6 * font;
    double best_x = p.left, best_y = p.top;
    long best = -1;
    for (const auto& corner : {std::pair{p.left, p.top}, std::pair{p.right - box_w, p.top},
                               std::pair{p.left, p.bottom - box_h}, std::pair{p.right - box_w, p.bottom - box_h}}) {
      const double cx = corner.first, cy = corner.second;  // (clang 14 cannot capture structured bindings)
      long covered = 0;
      auto inside = [&](double x, double y) {
        const auto [px, py] = p.pixel(x, y);
        return px >= cx - font && px <= cx + box_w + font && py >= cy - font && py <= cy + box_h + font;
      };
      for (const Series& sr : series)
        for (std::size_t i = 0; i < sr.x.size(); ++i) {
          covered += inside(sr.x[i], sr.y[i]);
          if (sr.line && i + 1 < sr.x.size())
            for (int k = 1; k < 8; ++k)
              covered +=
                  inside(sr.x[i] + k / 8.0 * (sr.x[i + 1] - sr.x[i]), sr.y[i] + k / 8.0 * (sr.y[i + 1] - sr.y[i]));
        }
      if (best < 0 || covered < best) {
        best = covered;
        best_x = cx;
        best_y = cy;
      }
    }
    int row = static_cast<int>(best_y + 1.4 * font);
    for (std::size_t k = 0; k < series.size(); ++k) {
      if (series[k].label.empty()) continue;
      const double lx = best_x + font;
      const Rgb colour = series_colour(series[k].colour >= 0 ? static_cast<std::size_t>(series[k].colour) : k);
      if (series[k].line) draw_line(img, lx, row - font / 3.0, lx + 2.0 * font, row - font / 3.0, 2.0 * line_w, colour);
      if (series[k].dot > 0.0) draw_dot(img, lx + font, row - font / 3.0, series[k].dot * line_w, colour);
      text.draw(img, static_cast<int>(lx + 2.6 * font), row, series[k].label, kInk);
      row += static_cast<int>(1.4 * font);
    }
  }
}

}  // namespace

Plot draw_plot(const std::vector<Series>& given, const PlotOptions& o) {
  if (o.width < 200 || o.height < 200 || o.width > 16384 || o.height > 16384)
    throw std::invalid_argument("plot size " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                                " px is outside 200..16384");
  const std::vector<Series> logged = o.log_x ? logged_series(given) : std::vector<Series>{};
  const std::vector<Series>& series = o.log_x ? logged : given;
  std::vector<Marker> markers = o.markers;
  if (o.log_x)
    for (Marker& m : markers) m.x = m.x > 0.0 ? std::log10(m.x) : std::numeric_limits<double>::quiet_NaN();
  const auto [x0, x1, y0, y1] = data_extent(series, markers);
  // Empty axes are a plot too when both are given (a movie's panel before
  // its first point).
  if (!std::isfinite(x0) && !(o.x_axis && o.y_axis)) throw std::invalid_argument("nothing to plot: no finite data");

  Plot p;
  p.x = o.x_axis  ? *o.x_axis
        : o.log_x ? Axis{std::floor(x0 + 1e-9), std::max(std::ceil(x1 - 1e-9), std::floor(x0 + 1e-9) + 1.0), 1.0}
                  : nice_axis(x0, x1);
  p.y = o.y_axis ? *o.y_axis : nice_axis(y0, y1);
  const int font = o.font > 0 ? o.font : std::max(12, o.height / 38);
  p.left = 6.0 * font;
  p.right = o.width - 1.5 * font;
  TextRenderer& text = TextRenderer::cached(font);
  // The y label sits above the axis, left; a long one beside a long title
  // would run into it, so then the plot area starts a row lower.
  const bool crowded = !o.title.empty() && !o.y_label.empty() &&
                       0.3 * font + text.measure(o.y_label) + font > 0.5 * (o.width - text.measure(o.title));
  p.top = (crowded ? 4.0 : 2.8) * font;
  p.bottom = o.height - 3.8 * font;
  p.image = Image(o.width, o.height, {255, 255, 255});
  const PlotCanvas canvas{p, o, text, font, std::max(1.5, font / 9.0), p.image};
  canvas.draw_ticks();
  canvas.draw_series(series);
  canvas.draw_markers(markers);
  if (o.current) {
    const auto [cx, cy] = p.pixel(o.current->first, o.current->second);
    draw_dot(p.image, cx, cy, 3.5 * canvas.line_w, {200, 30, 30});
  }
  canvas.draw_frame();
  canvas.draw_legend(series);
  return p;
}

}  // namespace ovaldem::render
