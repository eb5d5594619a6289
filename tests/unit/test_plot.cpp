// SPDX-License-Identifier: MIT
// Plots: data land on the expected pixels, ticks are round and cover the
// data, and malformed series files are named with their line or column.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "render/plot.hpp"
#include "run/series_csv.hpp"
#include "solver/random.hpp"

namespace ovaldem::solver {
namespace {

namespace fs = std::filesystem;
using render::Plot;

bool dark(const render::Rgb& c) { return c[0] <= 120 && c[0] == c[1] && c[1] == c[2]; }  // the ink of markers and ticks

// Ink-weighted centroid of the dark pixels within r of (x, y); none when
// there is no ink there (a marker not drawn, or drawn far off).
std::optional<std::pair<double, double>> centroid(const render::Image& img, double x, double y, int r) {
  double w = 0, sx = 0, sy = 0;
  for (int py = static_cast<int>(y) - r; py <= static_cast<int>(y) + r; ++py)
    for (int px = static_cast<int>(x) - r; px <= static_cast<int>(x) + r; ++px) {
      const render::Rgb c = img.pixel(px, py);
      if (!dark(c)) continue;
      const double ink = 255.0 - c[0];
      w += ink;
      sx += ink * (px + 0.5);
      sy += ink * (py + 0.5);
    }
  if (w < 5 * 255.0) return std::nullopt;
  return std::make_pair(sx / w, sy / w);
}

// The centres of the dark runs along a row (or a column) of the image,
// between pixels `from` and `to`: the tick marks a reader reads the axis by.
std::vector<double> dark_runs(const render::Image& img, int fixed, bool along_row, int from, int to) {
  std::vector<double> centres;
  int start = -1;
  for (int k = from; k <= to; ++k) {
    const bool ink = k < to && dark(along_row ? img.pixel(k, fixed) : img.pixel(fixed, k));
    if (ink && start < 0) start = k;
    if (!ink && start >= 0) {
      centres.push_back(0.5 * (start + k));
      start = -1;
    }
  }
  return centres;
}

// value -> pixel, least squares through the ticks (values lo, lo + step, ...).
std::pair<double, double> fit_ticks(const std::vector<double>& pixels, double first, double step) {
  const double n = static_cast<double>(pixels.size());
  double sv = 0, sp = 0, svv = 0, svp = 0;
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const double v = first + static_cast<double>(k) * step;
    sv += v;
    sp += pixels[k];
    svv += v * v;
    svp += v * pixels[k];
  }
  const double slope = (n * svp - sv * sp) / (n * svv - sv * sv);
  return {slope, (sp - slope * sv) / n};
}

TEST(Plot, MarkersAndLinesLandOnTheExpectedPixels) {
  render::PlotOptions o;
  o.grid = false;
  const std::vector<std::pair<double, double>> points = {{1.0, 2.0}, {7.5, 3.25}, {4.2, -1.7}};
  for (const auto& [x, y] : points) o.markers.push_back({x, y, ""});
  render::Series line;
  line.x = {-2.0, 12.0};
  line.y = {5.0, 5.0};
  const Plot p = render::draw_plot({line}, o);
  // The mapping a reader uses: the tick marks found in the image (just
  // outside the plot area, below it and left of it) at the axes' round values.
  const std::vector<double> x_ticks =
      dark_runs(p.image, static_cast<int>(p.bottom) + 3, true, static_cast<int>(p.left) + 1, p.image.width);
  std::vector<double> y_ticks =
      dark_runs(p.image, static_cast<int>(p.left) - 3, false, 0, static_cast<int>(p.bottom) + 2);
  std::reverse(y_ticks.begin(), y_ticks.end());  // rows run down, values up
  ASSERT_GE(x_ticks.size(), 3u);
  ASSERT_GE(y_ticks.size(), 3u);
  auto first = [](const render::Axis& a) { return std::ceil(a.lo / a.step - 1e-9) * a.step; };
  const auto [xs, x0] = fit_ticks(x_ticks, first(p.x), p.x.step);
  const auto [ys, y0] = fit_ticks(y_ticks, first(p.y), p.y.step);
  double worst = 0.0;
  for (const auto& [x, y] : points) {
    const double ex = x0 + xs * x, ey = y0 + ys * y;
    const auto c = centroid(p.image, ex, ey, 6);
    ASSERT_TRUE(c.has_value()) << "no marker ink within 6 px of (" << x << ", " << y << ")";
    worst = std::max({worst, std::abs(c->first - ex), std::abs(c->second - ey)});
  }
  std::printf("worst marker offset %.3f px\n", worst);
  EXPECT_LT(worst, 1.0);
  // The horizontal line y = 5: the most coloured row of a middle column.
  const int column = static_cast<int>(x0 + xs * 5.0);
  int best_row = 0, best = 256 * 3;
  for (int row = 0; row < p.image.height; ++row) {
    const render::Rgb c = p.image.pixel(column, row);
    if (c[2] > 150 && c[0] < 60 && c[0] + c[1] < best) {  // the first series is blue
      best = c[0] + c[1];
      best_row = row;
    }
  }
  EXPECT_NEAR(best_row + 0.5, y0 + ys * 5.0, 1.0);
}

TEST(Plot, TicksAreRoundAndCoverTheData) {
  Random rng(9);
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::pow(10.0, rng.uniform(-6.0, 6.0));
    double lo = rng.uniform(-1.0, 1.0) * scale, hi = lo + rng.uniform(0.01, 3.0) * scale;
    const render::Axis a = render::nice_axis(lo, hi);
    ASSERT_LE(a.lo, lo + 1e-12 * scale) << lo << " " << hi;
    ASSERT_GE(a.hi, hi - 1e-12 * scale) << lo << " " << hi;
    const double mantissa = a.step / std::pow(10.0, std::floor(std::log10(a.step)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 2.5) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << a.step;
    // The axis hugs the data: no more than half a step, or 4% of the span,
    // empty beyond either end; an end off the step's multiples only then.
    const double slack = std::max(0.5 * a.step, 0.04 * (hi - lo)) * (1.0 + 1e-9);
    EXPECT_LE(lo - a.lo, slack) << lo << " " << hi;
    EXPECT_LE(a.hi - hi, slack) << lo << " " << hi;
    const double ticks = std::floor(a.hi / a.step + 1e-9) - std::ceil(a.lo / a.step - 1e-9) + 1.0;
    EXPECT_LE(ticks, 13.0);
    EXPECT_GE(ticks, 2.0);
  }
}

std::string error_reading(const std::string& text) {
  const fs::path path = fs::temp_directory_path() / "ovaldem_series.csv";
  std::ofstream(path) << text;
  try {
    const run::SeriesTable t = run::read_series_csv(path.string());
    t.column("tau_Pa");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Issue 17: annotations never overlap each other or leave the plot, even
// for markers piled on one point (the cyclic peaks of a liquefied run all
// sit at the origin of its stress path) or at its corner.
TEST(Plot, MarkerLabelsNeitherOverlapNorLeaveThePlot) {
  render::PlotOptions o;
  render::Series line;
  line.x = {0.0, 100.0};
  line.y = {-50.0, 75.0};
  for (int k = 0; k < 6; ++k) o.markers.push_back({0.5 * k, 0.2 * k, std::string(1, static_cast<char>('A' + k))});
  o.markers.push_back({100.0, 75.0, "F"});  // the top right corner
  o.markers.push_back({100.0, 75.0, "G"});
  const Plot p = render::draw_plot({line}, o);
  ASSERT_EQ(p.marker_labels.size(), o.markers.size());
  for (std::size_t a = 0; a < p.marker_labels.size(); ++a) {
    const render::LabelBox& b = p.marker_labels[a];
    EXPECT_GE(b.x0, p.left) << o.markers[a].label;
    EXPECT_LE(b.x1, p.right) << o.markers[a].label;
    EXPECT_GE(b.y0, p.top) << o.markers[a].label;
    EXPECT_LE(b.y1, p.bottom) << o.markers[a].label;
    for (std::size_t c = a + 1; c < p.marker_labels.size(); ++c)
      EXPECT_FALSE(b.overlaps(p.marker_labels[c])) << o.markers[a].label << " and " << o.markers[c].label;
  }
}

TEST(Plot, MalformedSeriesAreNamed) {
  EXPECT_NE(error_reading("gamma,sigma_v_top_Pa\n0.1,5\n").find("no column 'tau_Pa'"), std::string::npos);
  EXPECT_NE(error_reading("gamma,tau_Pa\n0.1,5\n0.2\n").find("ovaldem_series.csv:3: 1 fields"), std::string::npos);
  EXPECT_NE(error_reading("gamma,tau_Pa\n0.1,5\n0.2,x7\n").find(":3: 'x7' is not a number (column tau_Pa)"),
            std::string::npos);
  EXPECT_EQ(error_reading("gamma,tau_Pa\n0.1,5\n0.2,7\n"), "");
}

}  // namespace
}  // namespace ovaldem::solver
