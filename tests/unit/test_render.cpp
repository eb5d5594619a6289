// SPDX-License-Identifier: MIT
// The off-screen renderer: exact colours, areas and orientations of the
// drawn ellipses, periodic images, PNG metadata round trip, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "render/colormap.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "synthetic_snapshot.hpp"

namespace ovaldem::render {
namespace {

namespace fs = std::filesystem;

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new GlContext;
    renderer_ = new EllipseRenderer(*gl_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete gl_;
  }
  static GlContext* gl_;
  static EllipseRenderer* renderer_;
};
GlContext* Render::gl_ = nullptr;
EllipseRenderer* Render::renderer_ = nullptr;

// A synthetic 8 cm x 5 cm cell with the given ellipses (x, y, theta, a, b, ux).
solver::Snapshot cell(const std::vector<std::array<double, 6>>& elements) {
  solver::Snapshot s = test::empty_cell(0.08, 0.05, "synthetic");
  for (const auto& e : elements) test::add_element(s, e[0], e[1], e[2], e[3], e[4], e[5]);
  return s;
}

FigureOptions plain(int width = 1600) {
  FigureOptions o;
  o.width = width;
  o.outline = false;
  o.range = std::pair<double, double>{0.0, 10.0};  // mm
  return o;
}

// World (x, y) -> pixel (column, row) from the figure's own metadata.
std::pair<int, int> pixel_of(const Figure& f, double x, double y) {
  const double mpp = std::stod(metadata_value(f.metadata, "MetresPerPixel"));
  const double ox = std::stod(metadata_value(f.metadata, "OriginX"));
  const double oy = std::stod(metadata_value(f.metadata, "OriginY"));
  return {static_cast<int>(std::floor((x - ox) / mpp)), static_cast<int>(std::floor((oy - y) / mpp))};
}

TEST_F(Render, CentrePixelsHaveExactlyTheColormapColour) {
  const solver::Snapshot s = cell({{0.02, 0.02, 0.3, 2e-3, 1e-3, 1e-3},
                                   {0.04, 0.03, 1.2, 1.5e-3, 1.5e-3, 5e-3},
                                   {0.06, 0.015, -0.7, 3e-3, 0.8e-3, 9.5e-3}});
  const Figure f = render_figure(*renderer_, s, plain());
  const Colormap viridis = Colormap::named("viridis");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto [c, r] = pixel_of(f, s.x[i], s.y[i]);
    const Rgb want = viridis.at(s.ux[i] * 1e3 / 10.0);
    EXPECT_EQ(f.image.pixel(c, r), want) << "element " << i;
  }
}

struct Moments {
  double area, cx, cy, angle_deg;
};

// Coverage-weighted moments of one ellipse of colour `fill` on white.
Moments moments(const Image& img, Rgb fill) {
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(255 - fill[static_cast<std::size_t>(j)]) > std::abs(255 - fill[static_cast<std::size_t>(k)])) k = j;
  double m0 = 0, mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb p = img.pixel(x, y);
      const double alpha = (255.0 - p[static_cast<std::size_t>(k)]) / (255.0 - fill[static_cast<std::size_t>(k)]);
      if (alpha <= 0.0) continue;
      const double px = x + 0.5, py = -(y + 0.5);  // y up
      m0 += alpha;
      mx += alpha * px;
      my += alpha * py;
      mxx += alpha * px * px;
      myy += alpha * py * py;
      mxy += alpha * px * py;
    }
  const double cx = mx / m0, cy = my / m0;
  const double cxx = mxx / m0 - cx * cx, cyy = myy / m0 - cy * cy, cxy = mxy / m0 - cx * cy;
  return {m0, cx, cy, 0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / std::numbers::pi};
}

// Only the cell of a figure (no plates, text or colorbar), and where it starts.
struct CellPixels {
  Image image;
  int x0, y0;
};
CellPixels cell_pixels(const Figure& f) {
  std::istringstream cellpx(metadata_value(f.metadata, "CellPixels"));
  int x0, y0, x1, y1;
  cellpx >> x0 >> y0 >> x1 >> y1;
  Image inside(x1 - x0, y1 - y0, {255, 255, 255});
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgb p = f.image.pixel(x, y);
      std::copy(p.begin(), p.end(), inside.at(x - x0, y - y0));
    }
  return {std::move(inside), x0, y0};
}

TEST_F(Render, EllipseAreaAndOrientationMatchTheShape) {
  const Colormap grey = Colormap::named("grey");
  double worst_area = 0.0, worst_angle = 0.0;
  for (double theta_deg : {0.0, 17.0, 45.0, 80.0, 123.0}) {
    for (int width : {800, 1600}) {
      const double a = 3e-3, b = 1.2e-3, theta = theta_deg * std::numbers::pi / 180.0;
      solver::Snapshot s = cell({{0.04, 0.025, theta, a, b, 2e-3}});
      s.has_top = true;
      FigureOptions o = plain(width);
      o.colormap = "grey";
      Figure f = render_figure(*renderer_, s, o);
      const Moments m = moments(cell_pixels(f).image, grey.at(0.2));
      const double mpp = std::stod(metadata_value(f.metadata, "MetresPerPixel"));
      const double expected = std::numbers::pi * a * b / (mpp * mpp);
      worst_area = std::max(worst_area, std::abs(m.area / expected - 1.0));
      double d = std::fmod(m.angle_deg - theta_deg + 540.0, 180.0) - 0.0;
      if (d > 90.0) d -= 180.0;
      worst_angle = std::max(worst_angle, std::abs(d));
    }
  }
  std::printf("worst area error %.3f%%, worst orientation error %.3f deg\n", 100.0 * worst_area, worst_angle);
  EXPECT_LT(worst_area, 0.01);
  EXPECT_LT(worst_angle, 0.5);
}

TEST_F(Render, ZoomMagnifiesAboutTheCentreAndKeepsTheFrameSize) {
  const solver::Snapshot s = cell({{0.05, 0.02, 0.4, 1.6e-3, 0.8e-3, 4e-3}});
  const Rgb fill = Colormap::named("viridis").at(0.4);
  const Figure whole = render_figure(*renderer_, s, plain(1000));
  FigureOptions o = plain(1000);
  o.zoom = 4.0;
  o.centre = std::pair{0.05, 0.02};
  const Figure zoomed = render_figure(*renderer_, s, o);
  EXPECT_EQ(zoomed.image.width, whole.image.width);
  EXPECT_EQ(zoomed.image.height, whole.image.height);
  // The window is a quarter of the cell each way, centred on the element.
  const Window w = zoomed.window;
  EXPECT_NEAR(w.x1 - w.x0, 0.02, 1e-15);
  EXPECT_NEAR(w.y1 - w.y0, 0.0125, 1e-15);
  EXPECT_NEAR(0.5 * (w.x0 + w.x1), 0.05, 1e-15);
  const CellPixels zoomed_cell = cell_pixels(zoomed);
  const Moments a = moments(cell_pixels(whole).image, fill), b = moments(zoomed_cell.image, fill);
  EXPECT_NEAR(b.area / a.area, 16.0, 16.0 * 0.005);  // area x zoom^2
  EXPECT_NEAR(b.angle_deg, 0.4 * 180.0 / std::numbers::pi, 0.02);
  const auto [c, r] = pixel_of(zoomed, 0.05, 0.02);  // the metadata follow the window
  EXPECT_NEAR(zoomed_cell.x0 + b.cx, c + 0.5, 0.6);
  EXPECT_NEAR(zoomed_cell.y0 - b.cy, r + 0.5, 0.6);
  EXPECT_EQ(zoomed.image.pixel(c, r), fill);
  // No plate inside a window that reaches neither; the bottom one where it does.
  const Rgb plate{90, 90, 90};
  // Just below the cell, where the bottom plate is drawn when it is shown.
  const auto plate_row = [&](const Figure& f) {
    std::istringstream cellpx(metadata_value(f.metadata, "CellPixels"));
    int x0, y0, x1, y1;
    cellpx >> x0 >> y0 >> x1 >> y1;
    return f.image.pixel((x0 + x1) / 2, y1 + 1);
  };
  EXPECT_EQ(plate_row(whole), plate);
  EXPECT_NE(plate_row(zoomed), plate);
  o.centre = std::pair{0.0, -1.0};  // beyond the corner: moved inside the cell
  const Figure corner = render_figure(*renderer_, s, o);
  EXPECT_DOUBLE_EQ(corner.window.x0, 0.0);
  EXPECT_DOUBLE_EQ(corner.window.y0, 0.0);
  EXPECT_EQ(plate_row(corner), plate);
  o.zoom = 100.0;
  EXPECT_THROW(render_figure(*renderer_, s, o), std::invalid_argument);
}

TEST_F(Render, AFixedTopKeepsTheFrameThroughADeposition) {
  solver::Snapshot falling = cell({{0.03, 0.04, 0.0, 2e-3, 1e-3, 0.0}});
  falling.has_top = false;  // no plate yet: by default the figure ends at the highest element
  solver::Snapshot settled = falling;
  settled.y[0] = 0.01;
  EXPECT_DOUBLE_EQ(default_top(falling), 0.042);
  FigureOptions o = plain(800);
  EXPECT_NE(figure_size(falling, o), figure_size(settled, o));
  o.top = 0.05;
  EXPECT_EQ(figure_size(falling, o), figure_size(settled, o));
  const Figure a = render_figure(*renderer_, falling, o), b = render_figure(*renderer_, settled, o);
  EXPECT_EQ(metadata_value(a.metadata, "MetresPerPixel"), metadata_value(b.metadata, "MetresPerPixel"));
  const auto [c, r] = pixel_of(b, 0.03, 0.01);
  EXPECT_EQ(b.image.pixel(c, r), Colormap::named("viridis").at(0.0));
  o.top = -1.0;
  EXPECT_THROW(render_figure(*renderer_, falling, o), std::invalid_argument);
}

TEST_F(Render, ADivergingColormapCentresItsAutomaticRangeOnZero) {
  const solver::Snapshot s = cell(
      {{0.02, 0.02, 0.0, 2e-3, 2e-3, 0.0}, {0.05, 0.02, 0.0, 2e-3, 2e-3, 3e-3}, {0.07, 0.03, 0.0, 2e-3, 2e-3, -1e-3}});
  FigureOptions o = plain(800);
  o.range.reset();
  o.colormap = "coolwarm";
  const Figure f = render_figure(*renderer_, s, o);
  EXPECT_DOUBLE_EQ(f.range.first, -3.0);  // mm: -max |u_x| .. max |u_x|
  EXPECT_DOUBLE_EQ(f.range.second, 3.0);
  const auto [c, r] = pixel_of(f, 0.02, 0.02);  // u_x = 0: the map's neutral middle
  EXPECT_EQ(f.image.pixel(c, r), Colormap::named("coolwarm").at(0.5));
  o.colormap = "viridis";  // sequential: the data's own range
  const Figure v = render_figure(*renderer_, s, o);
  EXPECT_DOUBLE_EQ(v.range.first, -1.0);
  EXPECT_DOUBLE_EQ(v.range.second, 3.0);
}

TEST_F(Render, ElementAcrossThePeriodicBoundaryShowsOnBothSides) {
  const solver::Snapshot s = cell({{0.0795, 0.02, 0.0, 2e-3, 2e-3, 8e-3}});  // reaches 1.5 mm past x = W
  const Figure f = render_figure(*renderer_, s, plain());
  const Rgb want = Colormap::named("viridis").at(0.8);
  const auto [left_c, r] = pixel_of(f, 0.0008, 0.02);  // inside the wrapped part
  const auto [right_c, r2] = pixel_of(f, 0.0790, 0.02);
  EXPECT_EQ(f.image.pixel(left_c, r), want);
  EXPECT_EQ(f.image.pixel(right_c, r2), want);
  const auto [outside_c, r3] = pixel_of(f, -0.0008, 0.02);  // left of the cell: clipped
  EXPECT_NE(f.image.pixel(outside_c, r3), want);
}

// Force chains: a contact between two elements, as a snapshot's network
// would list it (normal force fn, from i's centre to j's image).
void add_contact(solver::Snapshot& s, int i, int j, double jx, double fn) {
  solver::Contact c;
  c.i = i;
  c.j = j;
  c.jx = jx;
  c.jy = s.y[static_cast<std::size_t>(j)];
  c.fn = fn;
  c.shift = jx - s.x[static_cast<std::size_t>(j)];
  s.network.contacts.push_back(c);
  s.network.fx.assign(s.size(), 0.0);
}

// The ink across a vertical line through (x, y), from the colour `under`
// to black, in pixels: the drawn width of a horizontal segment there.
double ink_across(const Figure& f, double x, double y, Rgb under, int reach) {
  const auto [col, row] = pixel_of(f, x, y);
  double ink = 0.0;
  for (int r = row - reach; r <= row + reach; ++r) {
    const Rgb p = f.image.pixel(col, r);
    ink += static_cast<double>(under[1] - p[1]) / (under[1] - 25);  // kInk is (25, 25, 25)
  }
  return ink;
}

// The figure with force chains, the cap at 100 N, and its scale [px/m].
std::pair<Figure, double> with_forces(const EllipseRenderer& renderer, const solver::Snapshot& s) {
  FigureOptions o = plain(1600);
  o.forces = true;
  o.force_cap = 100.0;
  Figure f = render_figure(renderer, s, o);
  const double px_per_m = 1.0 / std::stod(metadata_value(f.metadata, "MetresPerPixel"));
  return {std::move(f), px_per_m};
}

// A segment's width at its middle follows its normal force: width =
// kForceWidth mean diameters at the cap, proportional below it.
TEST_F(Render, ForceChainWidthFollowsTheNormalForce) {
  const double r = 2e-3;
  // Pairs overlapping far enough that the line across a segment's middle
  // stays inside both elements.
  solver::Snapshot s = cell({{0.020, 0.02, 0.0, r, r, 5e-3},
                             {0.023, 0.02, 0.0, r, r, 5e-3},
                             {0.050, 0.03, 0.0, r, r, 5e-3},
                             {0.053, 0.03, 0.0, r, r, 5e-3}});
  add_contact(s, 0, 1, 0.023, 100.0);  // the cap
  add_contact(s, 2, 3, 0.053, 40.0);
  const auto [f, px_per_m] = with_forces(*renderer_, s);
  const Rgb fill = Colormap::named("viridis").at(0.5);
  const double diameter_px = 2 * r * px_per_m;
  const double full = ink_across(f, 0.0215, 0.02, fill, 16), part = ink_across(f, 0.0515, 0.03, fill, 16);
  std::printf("force chain widths: %.2f px at the cap (expected %.2f), %.2f px at 0.4 of it (expected %.2f)\n", full,
              kForceWidth * diameter_px, part, 0.4 * kForceWidth * diameter_px);
  EXPECT_NEAR(full, kForceWidth * diameter_px, 1.0);
  EXPECT_NEAR(part, 0.4 * kForceWidth * diameter_px, 1.0);
  EXPECT_EQ(metadata_value(f.metadata, "ForceCap"), "100");
  // Without --forces, nothing is drawn there.
  const Figure bare = render_figure(*renderer_, s, plain(1600));
  EXPECT_NEAR(ink_across(bare, 0.0215, 0.02, fill, 16), 0.0, 1e-9);
}

// A contact across the periodic boundary is drawn on both sides of the
// cell, each part clipped to it.
TEST_F(Render, PeriodicForceChainShowsOnBothSides) {
  const double r = 2e-3;
  solver::Snapshot s = cell({{0.0785, 0.02, 0.0, r, r, 5e-3}, {0.0015, 0.02, 0.0, r, r, 5e-3}});
  add_contact(s, 0, 1, 0.0815, 100.0);  // j's image beyond x = W
  const auto [f, px_per_m] = with_forces(*renderer_, s);
  const Rgb fill = Colormap::named("viridis").at(0.5);
  const double want = kForceWidth * 2 * r * px_per_m;
  EXPECT_NEAR(ink_across(f, 0.0795, 0.02, fill, 16), want, 1.0);  // right of the cell
  EXPECT_NEAR(ink_across(f, 0.0005, 0.02, fill, 16), want, 1.0);  // and its left edge
}

TEST_F(Render, FrameSizeStaysWhenElementsReachIntoTheTopPlate) {
  // Glued ovals overlap the top plate a little, by amounts that change as
  // they move; a movie's frames must keep one size regardless.
  const Figure below = render_figure(*renderer_, cell({{0.03, 0.02, 0.5, 2e-3, 1e-3, 4e-3}}), plain(800));
  const Figure into = render_figure(*renderer_, cell({{0.03, 0.0495, 0.5, 2e-3, 1e-3, 4e-3}}), plain(800));
  EXPECT_EQ(below.image.height, into.image.height);
  EXPECT_EQ(below.image.width, into.image.width);
}

TEST_F(Render, PngRoundTripsPixelsAndMetadata) {
  const solver::Snapshot s = cell({{0.03, 0.02, 0.5, 2e-3, 1e-3, 4e-3}});
  const Figure f = render_figure(*renderer_, s, plain(600));
  const std::string path = (fs::temp_directory_path() / "ovaldem_roundtrip.png").string();
  write_png(path, f.image, f.metadata, 300);
  const PngFile back = read_png(path);
  EXPECT_EQ(back.dpi, 300);
  EXPECT_EQ(back.image.width, f.image.width);
  EXPECT_EQ(back.image.rgb, f.image.rgb);
  for (const auto& [k, v] : f.metadata) EXPECT_EQ(metadata_value(back.text, k), v) << k;
  EXPECT_EQ(metadata_value(back.text, "Quantity"), "ux");
  EXPECT_EQ(metadata_value(back.text, "Colormap"), "viridis");
  fs::remove(path);
}

TEST_F(Render, BadSizeAndUnwritablePathGiveClearErrorsAndNoFile) {
  const solver::Snapshot s = cell({{0.03, 0.02, 0.5, 2e-3, 1e-3, 4e-3}});
  FigureOptions o = plain(20000);
  try {
    render_figure(*renderer_, s, o);
    FAIL() << "accepted a 20000 px figure";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("20000"), std::string::npos) << e.what();
  }
  const Figure f = render_figure(*renderer_, s, plain(400));
  EXPECT_THROW(write_png("/nonexistent-dir/fig.png", f.image, f.metadata), std::runtime_error);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/fig.png.part"));
  const std::string junk = (fs::temp_directory_path() / "ovaldem_corrupt.png").string();
  write_png(junk, f.image, f.metadata);
  fs::resize_file(junk, fs::file_size(junk) / 2);
  try {
    read_png(junk);
    FAIL() << "read a truncated PNG";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
  }
  std::ofstream(junk) << "not a png";
  EXPECT_THROW(read_png(junk), std::runtime_error);
  fs::remove(junk);
}

}  // namespace
}  // namespace ovaldem::render
