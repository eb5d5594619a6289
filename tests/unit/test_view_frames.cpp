// SPDX-License-Identifier: MIT
// The viewer's frames and figures (apps/view): each equals what `ovaldem
// render` makes of the same state with the same options, panels, zoom and
// windows included.

#include "view_fixture.hpp"

namespace ovaldem::view {
namespace {

TEST_F(View, PageIsSelfContained) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(r->body.find("<title>ovaldem view</title>"), std::string::npos);
  for (const char* external : {"src=\"http", "href=\"http", "src=\"//", "href=\"//", "@import", "url(http"})
    EXPECT_EQ(r->body.find(external), std::string::npos) << external;
  // Its stylesheet, the study page's too, from the same server.
  EXPECT_NE(r->body.find("<link rel=\"stylesheet\" href=\"/page.css\">"), std::string::npos);
  const auto css = s.client().Get("/page.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->status, 200);
  EXPECT_EQ(css->get_header_value("Content-Type"), "text/css; charset=utf-8");
  EXPECT_NE(css->body.find("--ink"), std::string::npos);
  for (const char* external : {"@import", "url("}) EXPECT_EQ(css->body.find(external), std::string::npos) << external;
}

TEST_F(View, InfoAndStatusDescribeTheStates) {
  Served s(*states_, nullptr);
  const auto info = s.client().Get("/api/info");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->status, 200);
  EXPECT_EQ(json_field(info->body, "title"), "tiny-shear");
  EXPECT_EQ(json_field(info->body, "live"), "false");
  EXPECT_EQ(json_field(info->body, "frames"), std::to_string(states_->count()));
  bool coordination = false;
  const nlohmann::json parsed = nlohmann::json::parse(info->body);
  for (const auto& q : parsed["quantities"]) coordination |= q["key"] == "coordination";
  EXPECT_TRUE(coordination) << info->body;
  const auto status = s.client().Get("/api/status");
  ASSERT_TRUE(status);
  EXPECT_EQ(json_field(status->body, "run"), "null");
  EXPECT_EQ(json_field(status->body, "state"), "idle");  // the movie job
}

TEST_F(View, FrameFitsTheBoxAndEqualsTheFigureRenderedDirectly) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=1&width=900&height=700&color=rotation&cmap=coolwarm&arrows=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  const std::string info = r->get_header_value("X-Frame-Info");
  const render::PngFile png = decode(r->body, "frame.png");
  EXPECT_LE(png.image.width, 900);
  EXPECT_LE(png.image.height, 700);
  EXPECT_GT(png.image.height, 650);  // the tall specimen fills the height
  EXPECT_EQ(json_field(info, "index"), "1");
  EXPECT_EQ(json_field(info, "width"), std::to_string(png.image.width));
  EXPECT_EQ(render::metadata_value(png.text, "Quantity"), "rotation");
  EXPECT_EQ(render::metadata_value(png.text, "Colormap"), "coolwarm");

  // The same figure made here, as `ovaldem render` makes it.
  render::FigureOptions o;
  o.width = std::stoi(json_field(info, "figure_width"));
  o.quantity = render::Quantity::kRotation;
  o.colormap = "coolwarm";
  o.arrows = true;
  const render::Figure direct = render_directly(*states_->frame(1), o);
  ASSERT_EQ(direct.image.width, png.image.width);
  ASSERT_EQ(direct.image.height, png.image.height);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb) << "the served frame differs from the direct render";
  EXPECT_EQ(render::metadata_value(direct.metadata, "RangeHigh"), render::metadata_value(png.text, "RangeHigh"));
}

// The force-chain toggle: the served frame with forces=1 and coloured by
// an element stress is the figure `ovaldem render --forces` makes.
TEST_F(View, ForceChainsAndStressColoursAreServed) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=1&width=700&height=600&color=mean-stress&forces=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const render::PngFile png = decode(r->body, "frame.png");
  EXPECT_EQ(render::metadata_value(png.text, "Quantity"), "mean-stress");
  EXPECT_FALSE(render::metadata_value(png.text, "ForceCap").empty());
  render::FigureOptions o;
  o.width = std::stoi(json_field(r->get_header_value("X-Frame-Info"), "figure_width"));
  o.quantity = render::Quantity::kMeanStress;
  o.forces = true;
  const render::Figure direct = render_directly(*states_->frame(1), o);
  ASSERT_EQ(direct.image.width, png.image.width);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb) << "the served frame differs from the direct render";
  o.forces = false;
  EXPECT_FALSE(render_directly(*states_->frame(1), o).image.rgb == png.image.rgb) << "no force chains drawn";
}

TEST_F(View, FrameInfoCarriesTheShearZoneOfTheParticles) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const std::string info = c.Get("/api/frame?index=2&width=600&height=600")->get_header_value("X-Frame-Info");
  const solver::Snapshot& snap = *states_->frame(2);
  const double d = analysis::mean_diameter(snap);
  const analysis::BandWidth want = analysis::measure_band(analysis::displacement_profile(snap, d));
  EXPECT_NEAR(std::stod(json_field(info, "fwhm_d")), want.fwhm / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "w10_90_d")), want.w10_90 / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "erf_d")), want.erf / d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "mean_diameter_mm")), 1e3 * d, 1e-8);
  EXPECT_NEAR(std::stod(json_field(info, "jump_d")), want.jump / d, 1e-8);
}

TEST_F(View, ZoomKeepsTheFrameAndShowsAQuarterOfTheCell) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto whole = c.Get("/api/frame?index=2&width=800&height=800");
  const auto zoomed = c.Get("/api/frame?index=2&width=800&height=800&zoom=4&cx=15&cy=20");
  ASSERT_TRUE(whole && zoomed);
  ASSERT_EQ(zoomed->status, 200) << zoomed->body;
  const std::string a = whole->get_header_value("X-Frame-Info"), b = zoomed->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(a, "width"), json_field(b, "width"));
  EXPECT_EQ(json_field(a, "height"), json_field(b, "height"));
  double u[4], w[4];
  std::sscanf(json_field(a, "window_mm").c_str(), "[%lf,%lf,%lf,%lf]", &u[0], &u[1], &u[2], &u[3]);
  std::sscanf(json_field(b, "window_mm").c_str(), "[%lf,%lf,%lf,%lf]", &w[0], &w[1], &w[2], &w[3]);
  EXPECT_EQ(u[0], 0.0);  // the whole 30 mm cell unzoomed
  EXPECT_NEAR(u[1], 30.0, 1e-9);
  EXPECT_NEAR(w[3] - w[2], 0.25 * (u[3] - u[2]), 1e-6);
  EXPECT_NEAR(w[1] - w[0], 7.5, 1e-6);
  EXPECT_NEAR(0.5 * (w[0] + w[1]), 15.0, 1e-6);
  EXPECT_NEAR(0.5 * (w[2] + w[3]), 20.0, 1e-6);
  EXPECT_NE(whole->body, zoomed->body);
}

TEST_F(View, StressPanelJoinsTheFrameInsideTheBox) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/frame?index=2&width=1000&height=600&panel=1");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const std::string info = r->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(info, "panel"), "true");
  const render::PngFile png = decode(r->body, "panel.png");
  EXPECT_LE(png.image.width, 1000);
  EXPECT_GT(png.image.width, std::stoi(json_field(info, "figure_width")) + 300);
}

// Issue 19: the band's evolution beside the stress panel. The curves are
// the particles' widths of the frames up to the one shown (as `ovaldem band
// STATES`), and the served frame is the stress-panel frame with the band
// panel joined by the same code (a box wide enough that both frames are as
// tall as the box allows, so the figure is the same).
TEST_F(View, BandPanelShowsTheWidthsUpToTheFrameBesideTheStressPanel) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto one = c.Get("/api/frame?index=2&width=4000&height=600&panel=1");
  const auto two = c.Get("/api/frame?index=2&width=4000&height=600&panel=1&band=1");
  ASSERT_TRUE(one && two);
  ASSERT_EQ(two->status, 200) << two->body;
  const std::string info = two->get_header_value("X-Frame-Info");
  EXPECT_EQ(json_field(info, "band_panel"), "true");
  EXPECT_EQ(json_field(one->get_header_value("X-Frame-Info"), "band_panel"), "false");
  const render::BandHistory h = states_->band_history(2);
  ASSERT_EQ(h.fwhm.x.size(), 2u);  // frames 1 and 2: frame 0 is before the shear
  for (std::size_t k = 0; k < 2; ++k) {
    const solver::Snapshot& snap = *states_->frame(k + 1);
    const double d = analysis::mean_diameter(snap);
    const analysis::BandWidth want = analysis::measure_band(analysis::displacement_profile(snap, d));
    EXPECT_NEAR(h.fwhm.x[k], 100.0 * snap.gamma, 1e-12);
    EXPECT_NEAR(h.fwhm.y[k], want.fwhm / d, 1e-12);
    EXPECT_NEAR(h.w10_90.y[k], want.w10_90 / d, 1e-12);
    EXPECT_NEAR(h.erf.y[k], want.erf / d, 1e-12);
    EXPECT_NEAR(h.centre.y[k], (want.centre - snap.y_bottom) / d, 1e-12);
  }
  const render::PngFile with_stress = decode(one->body, "stress.png");
  const render::PngFile with_both = decode(two->body, "band.png");
  const render::Image expected =
      render::with_band_panel(with_stress.image, std::stoi(json_field(info, "figure_width")), h, states_->band_axes());
  ASSERT_EQ(with_both.image.width, expected.width);
  ASSERT_EQ(with_both.image.height, expected.height);
  EXPECT_TRUE(with_both.image.rgb == expected.rgb) << "the band panel is not the history drawn beside the frame";
  // In a box that width-limits the frame, both panels still fit it.
  const auto boxed = c.Get("/api/frame?index=2&width=1200&height=600&panel=1&band=1");
  const render::PngFile small = decode(boxed->body, "boxed.png");
  EXPECT_LE(small.image.width, 1200);
  EXPECT_GT(small.image.width, std::stoi(json_field(boxed->get_header_value("X-Frame-Info"), "figure_width")) + 400);
}

TEST_F(View, FigureIsADownloadWithTheMetadataOfRender) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/figure?index=2&width=1200&dpi=150&zoom=2&cx=10&cy=10");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Disposition"), "attachment; filename=\"state_00002-2-ux.png\"");
  const render::PngFile png = decode(r->body, "figure.png");
  EXPECT_EQ(png.image.width, 1200);
  EXPECT_EQ(png.dpi, 150);
  render::FigureOptions o;
  o.width = 1200;
  o.zoom = 2.0;
  o.centre = std::pair{0.010, 0.010};
  const render::Figure direct = render_directly(*states_->frame(2), o);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb);
  EXPECT_EQ(direct.metadata, png.text);  // every key and value, in order
  const auto bad = s.client().Get("/api/figure?index=2&width=1200&dpi=0");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
}

// An incremental field (issue 27): the frame over the window before it, as
// `ovaldem render --color-by dux` draws it, its window in the metadata; a
// window out of range is refused.
TEST_F(View, DuxFigureIsTheFrameOverItsWindow) {
  Served s(*states_, nullptr);
  const auto r = s.client().Get("/api/figure?index=2&width=800&color=dux&window=0.005");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const render::PngFile png = decode(r->body, "figure.png");
  render::FigureOptions o;
  o.width = 800;
  o.quantity = render::Quantity::kDux;
  const solver::Snapshot start = *states_->frame(1), end = *states_->frame(2);
  ASSERT_TRUE(start.has_reference && end.gamma - start.gamma > 0.99 * 0.005) << "the tiny case's states are 0.5% apart";
  const render::Figure direct =
      render_directly(analysis::incremental(end, analysis::window_start(start, "frame 1"), 0.005, "frame 2"), o);
  EXPECT_TRUE(direct.image.rgb == png.image.rgb);
  EXPECT_EQ(render::metadata_value(png.text, "WindowStartState"), "frame 1");
  EXPECT_EQ(render::metadata_value(png.text, "WindowStrain"), "0.0050000000000000001");
  const auto bad = s.client().Get("/api/figure?index=2&width=800&color=dux&window=5");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
}

}  // namespace
}  // namespace ovaldem::view
