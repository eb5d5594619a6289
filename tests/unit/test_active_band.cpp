// SPDX-License-Identifier: MIT
// The active band (issue 27): incremental fields over a strain window, their
// frames read back from PNGs and from an H.264 movie, one answer for a
// profile with two near-equal bands, the rotation width, and the window's
// start among earlier snapshots.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "analysis/active_band.hpp"
#include "analysis/shear_zone.hpp"
#include "analysis/strain_window.hpp"
#include "gl_suite.hpp"
#include "render/figure.hpp"
#include "render/frame_band.hpp"
#include "render/gl_context.hpp"
#include "render/video_encoder.hpp"
#include "synthetic_snapshot.hpp"

namespace ovaldem::analysis {
namespace {

namespace fs = std::filesystem;

constexpr double kD = 0.001;  // the synthetic specimens' disks [m]

// A dense grid of 1 mm disks in an 8 cm x 6 cm cell, displaced by u(y) and
// rotated by theta(y) since the start of shear; the top plate has travelled
// `top_x`.
template <class U, class Theta>
solver::Snapshot grid_specimen(double top_x, double gamma, U u, Theta theta) {
  solver::Snapshot s = test::empty_cell(0.08, 0.06, "synthetic");
  for (double y = 0.0006; y < 0.06; y += 0.0011)
    for (double x = 0.0006; x < 0.08; x += 0.0011) {
      test::add_element(s, x, y, 0.0, 0.5 * kD, 0.5 * kD, u(y));
      s.rotation.back() = theta(y);
    }
  s.top_x = top_x;
  s.gamma = gamma;
  return s;
}

double erf_step(double y, double c, double w) { return 0.5 * (1.0 + std::erf((y - c) / w)); }

class ActiveBand : public test::GlSuite {};

// The acceptance's field: over 45 frames an erf band of the incremental
// u_x drifts (centre 18 -> 36 mm, 0.4 d a frame) and widens (w 3 -> 8 mm),
// while the top plate's travel over the window grows from 1% of its last
// value to all of it. Coloured by u_x with one range for the movie (the last
// frame's), the first frame's jump would span 1% of the colours (2.5 of
// 256 levels); coloured by dux, every frame spans 0..1. Read from each
// frame's PNG and from an H.264 movie at crf 20 with its own metadata, in
// bins of half a disk: the erf width within 5% and the centre within 0.5 d
// in every frame. (Measured: 4.2% and 0.03 d from the PNGs, 3.3% and 0.19 d
// from the movie; the worst width is the narrowest band's, 3 disks, whose
// profile the rows of disks make a staircase of: the particles themselves
// give 2.7% there.)
TEST_F(ActiveBand, DriftingWideningErfBandComesBackFromPngsAndMovieOfDux) {
  const int n = 45;
  const double travel_last = 0.006;  // [m]
  struct Field {
    double c, w, travel;
  };
  std::vector<Field> fields;
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    fields.push_back({0.018 + 0.018 * s, 0.003 + 0.005 * s, travel_last * (0.01 + 0.99 * s)});
  }
  const std::string path = (fs::temp_directory_path() / "ovaldem_dux_crf20.mp4").string();
  std::vector<render::Metadata> meta;
  double png_width = 0.0, png_centre = 0.0;
  {
    std::unique_ptr<render::VideoEncoder> video;
    for (const Field& f : fields) {
      const solver::Snapshot start = grid_specimen(
          0.0, 0.0, [](double) { return 0.0; }, [](double) { return 0.0; });
      const solver::Snapshot now = grid_specimen(
          f.travel, 0.1, [&](double y) { return f.travel * erf_step(y, f.c, f.w); }, [](double) { return 0.0; });
      const solver::Snapshot inc = incremental(now, window_start(start, "start"), 0.02, "end");
      render::FigureOptions o;
      o.width = 1600;
      o.quantity = render::Quantity::kDux;
      const render::Figure fig = render::render_figure(*renderer_, inc, o);
      ASSERT_EQ(fig.range, (std::pair<double, double>{0.0, 1.0}));
      const render::PngFile png{fig.image, fig.metadata, 300};
      const render::FrameCalibration cal = render::calibrate(png, "dux frame", {});
      const BandWidth b = measure_band(render::frame_profile(png, cal, 0.5 * kD));
      png_width = std::max(png_width, std::abs(b.erf / f.w - 1.0));
      png_centre = std::max(png_centre, std::abs(b.centre - f.c) / kD);
      EXPECT_NEAR(b.jump, f.travel, 0.02 * f.travel) << "the jump is u_x over the window in metres";
      render::VideoOptions v;
      v.crf = 20;
      if (!video) video = std::make_unique<render::VideoEncoder>(path, fig.image.width, fig.image.height, v);
      video->add(fig.image);
      meta.push_back(fig.metadata);
    }
    video->finish();
  }
  double movie_width = 0.0, movie_centre = 0.0;
  const long frames = render::for_each_frame(path, [&](long k, const render::Image& image) {
    const render::PngFile frame{image, meta[static_cast<std::size_t>(k)], 0};
    render::FrameCalibration cal = render::calibrate(frame, "movie frame", {});
    cal.colour_tolerance = render::kVideoTolerance;
    const BandWidth b = measure_band(render::frame_profile(frame, cal, 0.5 * kD));
    const Field& f = fields[static_cast<std::size_t>(k)];
    movie_width = std::max(movie_width, std::abs(b.erf / f.w - 1.0));
    movie_centre = std::max(movie_centre, std::abs(b.centre - f.c) / kD);
    return true;
  });
  fs::remove(path);
  std::printf("dux frames: PNG erf width within %.2f%%, centre within %.3f d; movie (crf 20) %.2f%%, %.3f d\n",
              100 * png_width, png_centre, 100 * movie_width, movie_centre);
  EXPECT_EQ(frames, n);
  EXPECT_LT(png_width, 0.05);
  EXPECT_LT(png_centre, 0.5);
  EXPECT_LT(movie_width, 0.05);
  EXPECT_LT(movie_centre, 0.5);
}

// Two bands of near-equal slope (two erf steps, at 15 and 42 mm), whose
// heights trade places by 2% from one window to the next. The highest
// slope (the rule before issue 27) jumps from one band to the other every
// window; measure_band gives one band in every window, alone (the peak
// nearest the erf centre) and tracked (the peak nearest the previous
// window's), with the same widths.
TEST(ActiveBandTracking, TwoNearEqualPeaksGiveOneAnswerOverConsecutiveWindows) {
  const double w = 0.003;
  auto profile = [&](int window) {
    const double tilt = window % 2 == 0 ? 0.01 : -0.01;
    Profile p;
    for (double y = 0.0005; y < 0.06; y += 0.001) {
      p.y.push_back(y);
      p.ux.push_back((0.5 + tilt) * erf_step(y, 0.015, w) + (0.5 - tilt) * erf_step(y, 0.042, w));
    }
    return p;
  };
  const BandWidth first = measure_band(profile(0));
  EXPECT_NEAR(measure_band(profile(0)).peak, first.peak, 1e-15) << "one window, one answer";
  auto highest = [](const BandWidth& b, const Profile& p) {
    return p.y[static_cast<std::size_t>(std::max_element(b.slope.begin(), b.slope.end()) - b.slope.begin())];
  };
  int highest_jumps = 0;
  BandWidth previous = first;
  for (int k = 1; k < 8; ++k) {
    const BandWidth alone = measure_band(profile(k));
    highest_jumps += std::abs(highest(alone, profile(k)) - highest(previous, profile(k - 1))) > 0.01;
    EXPECT_NEAR(alone.peak, first.peak, 0.5 * kD) << "window " << k << " alone";
    const BandWidth tracked = measure_band(profile(k), &previous);
    EXPECT_NEAR(tracked.peak, first.peak, 0.5 * kD) << "window " << k;
    EXPECT_NEAR(tracked.fwhm, first.fwhm, 0.1 * first.fwhm) << "window " << k;
    EXPECT_NEAR(tracked.fwhm, 1.6651 * w, 0.1 * 1.6651 * w) << "the fwhm is of one band, not of both";
    previous = tracked;
  }
  std::printf("two bands: the highest slope jumped %d times in 7 windows; measure_band's peak, none\n", highest_jumps);
  EXPECT_EQ(highest_jumps, 7) << "the test's bands are not near-equal enough to make the highest slope flip";
}

// A band that dies: the tracked peak is left once it falls under half of
// the other band's slope.
TEST(ActiveBandTracking, ABandIsLeftWhenItFallsUnderHalfOfTheOther) {
  auto profile = [](double share_low) {
    Profile p;
    for (double y = 0.0005; y < 0.06; y += 0.001) {
      p.y.push_back(y);
      p.ux.push_back(share_low * erf_step(y, 0.015, 0.003) + (1.0 - share_low) * erf_step(y, 0.042, 0.003));
    }
    return p;
  };
  const BandWidth low = measure_band(profile(0.6));
  ASSERT_NEAR(low.peak, 0.015, kD);
  EXPECT_NEAR(measure_band(profile(0.4), &low).peak, 0.015, kD) << "tracked while above half of the other";
  EXPECT_NEAR(measure_band(profile(0.3), &low).peak, 0.042, kD) << "left below half";
}

// The rotation width: |d theta| a Gaussian of s = 4 mm about 30 mm over a
// background of a fifth of its height comes back within 5% from the
// particles and from a frame of drotation.
TEST_F(ActiveBand, RotationWidthOfAGaussianBandFromParticlesAndFrame) {
  const double sd = 0.004, travel = 0.002;
  // The spin of the band: dtheta d / dU from -0.1 (background) to -0.6.
  auto theta = [&](double y) { return -(travel / kD) * (0.1 + 0.5 * std::exp(-0.5 * std::pow((y - 0.03) / sd, 2))); };
  const solver::Snapshot start = grid_specimen(
      0.0, 0.0, [](double) { return 0.0; }, [](double) { return 0.0; });
  const solver::Snapshot now = grid_specimen(
      travel, 0.02, [&](double y) { return travel * erf_step(y, 0.03, sd * std::sqrt(2.0)); }, theta);
  const solver::Snapshot inc = incremental(now, window_start(start, "start"), 0.02, "end");
  const double particles = rotation_width(rotation_profile(inc, kD));
  render::FigureOptions o;
  o.width = 1600;
  o.quantity = render::Quantity::kDrotation;
  o.colormap = render::default_colormap(o.quantity);
  const render::Figure fig = render::render_figure(*renderer_, inc, o);
  const render::PngFile png{fig.image, fig.metadata, 300};
  const double frame = rotation_width(render::frame_profile(png, render::calibrate(png, "drotation", {}), kD));
  std::printf("rotation width of s = 4 mm: particles %.3f mm, frame %.3f mm\n", 1e3 * particles, 1e3 * frame);
  EXPECT_NEAR(particles, sd, 0.05 * sd);
  EXPECT_NEAR(frame, sd, 0.05 * sd);
}

// Where a window starts: the latest earlier snapshot a window before
// (states 1% apart are saved at the first step past their strain, so
// 0.019999 counts as 2%), or the earliest while the shear is younger.
TEST(StrainWindow, StartsAtTheLatestSnapshotAWindowBefore) {
  const std::vector<double> g{0.0, 0.0100004, 0.0200001, 0.0300004};
  EXPECT_EQ(choose_window_start(g, 0.0399999, 0.02), std::optional<std::size_t>(2));
  EXPECT_EQ(choose_window_start(g, 0.05, 0.02), std::optional<std::size_t>(3));
  EXPECT_EQ(choose_window_start(g, 0.015, 0.02), std::optional<std::size_t>(0)) << "younger than a window";
  EXPECT_EQ(choose_window_start({}, 0.015, 0.02), std::nullopt);
  // A stream: each snapshot's window, the top plate's travel over it, and
  // the increments counted from its start.
  WindowHistory h(0.02);
  for (int k = 0; k <= 6; ++k) {
    const double gamma = 0.01 * k, top = 0.035 * gamma;
    solver::Snapshot s = grid_specimen(
        top, gamma, [&](double y) { return top * y / 0.06; }, [&](double) { return -gamma; });
    const solver::Snapshot inc = h.next(s, "s" + std::to_string(k));
    ASSERT_TRUE(inc.window);
    const double gamma0 = k < 2 ? 0.0 : 0.01 * (k - 2);
    EXPECT_NEAR(inc.window->gamma0, gamma0, 1e-12) << k;
    EXPECT_EQ(inc.window->start_name, "s" + std::to_string(k < 2 ? 0 : k - 2));
    EXPECT_EQ(inc.window->end_name, "s" + std::to_string(k));
    EXPECT_NEAR(inc.window->top_dx, 0.035 * (gamma - gamma0), 1e-15);
    EXPECT_NEAR(inc.rotation[0], -(gamma - gamma0), 1e-15);
    EXPECT_NEAR(inc.ux[0], s.ux[0] * (gamma - gamma0) / std::max(gamma, 1e-300), 1e-15);
  }
  // A start from another specimen is refused.
  const solver::Snapshot a = grid_specimen(
      0.0, 0.0, [](double) { return 0.0; }, [](double) { return 0.0; });
  solver::Snapshot b = a;
  b.x.pop_back();
  b.ux.pop_back();
  EXPECT_THROW(incremental(a, window_start(b, "other"), 0.02, "now"), std::invalid_argument);
}

// The meter over windows: the windows inside the range count, and the mean
// and spread of a band of known width that wanders come out.
TEST(ActiveBandMeter, MeanAndSpreadOverTheWindowsInTheRange) {
  ActiveBandMeter meter({0.02, 0.2, 0.3});
  std::vector<double> in_range;
  for (int k = 2; k <= 30; ++k) {
    const double gamma = 0.01 * k, w = 0.003 + 0.0005 * (k % 3);
    solver::Snapshot start = grid_specimen(
        0.0, gamma - 0.02, [](double) { return 0.0; }, [](double) { return 0.0; });
    solver::Snapshot now = grid_specimen(
        0.001, gamma, [&](double y) { return 0.001 * erf_step(y, 0.03, w); }, [](double) { return 0.0; });
    meter.add(incremental(now, window_start(start, "a"), 0.02, "b"));
    if (gamma - 0.02 >= 0.2 - 1e-9 && gamma <= 0.3 + 1e-9) in_range.push_back(w / kD);
  }
  const std::optional<ovaldem::analysis::ActiveBand> a = meter.result();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->windows, 9);
  const Spread want = spread_of(in_range);
  EXPECT_NEAR(a->erf.mean, want.mean, 0.03 * want.mean);
  EXPECT_NEAR(a->erf.sd, want.sd, 0.1 * want.sd + 0.02);
  EXPECT_NEAR(a->centre.mean, 30.0, 0.3);
}

}  // namespace
}  // namespace ovaldem::analysis
