// SPDX-License-Identifier: MIT
// Shear-zone width: known erf profiles come back with their width from
// particles and from rendered frames; frame and particles agree on a
// sheared specimen; bad frames give clear errors.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gl_suite.hpp"
#include "helpers.hpp"
#include "render/figure.hpp"
#include "render/frame_band.hpp"
#include "render/gl_context.hpp"
#include "render/video_encoder.hpp"
#include "solver/shear_test.hpp"
#include "solver/snapshot.hpp"
#include "solver/specimen.hpp"
#include "synthetic_snapshot.hpp"

namespace ovaldem::analysis {
namespace {

namespace fs = std::filesystem;

// A dense grid of 1 mm disks in an 8 cm x 6 cm cell displaced by
// u_x = J/2 (1 + erf((y - c) / w)).
solver::Snapshot erf_specimen(double c, double w, double jump) {
  solver::Snapshot s = test::empty_cell(0.08, 0.06, "erf profile");
  for (double y = 0.0006; y < 0.06; y += 0.0011)
    for (double x = 0.0006; x < 0.08; x += 0.0011)
      test::add_element(s, x, y, 0.0, 0.0005, 0.0005, 0.5 * jump * (1.0 + std::erf((y - c) / w)));
  return s;
}

render::PngFile frame_of(const render::Figure& f) { return {f.image, f.metadata, 300}; }

class ShearZone : public test::GlSuite {};

TEST_F(ShearZone, KnownErfProfilesComeBackWithTheirWidth) {
  double worst_frame = 0.0, worst_particles = 0.0, worst_fwhm = 0.0;
  for (double w : {0.004, 0.008, 0.012})
    for (double c : {0.024, 0.036}) {
      const solver::Snapshot s = erf_specimen(c, w, 0.02);
      const BandWidth from_particles = measure_band(displacement_profile(s, 0.001));
      render::FigureOptions o;
      o.width = 1600;
      o.range = std::pair<double, double>{0.0, 20.0};  // mm
      const render::Figure f = render::render_figure(*renderer_, s, o);
      const render::PngFile png = frame_of(f);
      const render::FrameCalibration cal = render::calibrate(png, "synthetic", {});
      const BandWidth from_frame = measure_band(render::frame_profile(png, cal, 0.001));
      worst_frame = std::max(worst_frame, std::abs(from_frame.erf / w - 1.0));
      worst_particles = std::max(worst_particles, std::abs(from_particles.erf / w - 1.0));
      worst_fwhm = std::max(worst_fwhm, std::abs(from_frame.fwhm / (1.6651 * w) - 1.0));
      EXPECT_NEAR(from_frame.centre, c, 0.05 * w);
      EXPECT_NEAR(from_frame.w10_90, 1.8124 * w, 0.05 * 1.8124 * w + 0.001);
    }
  std::printf("erf width error: frames %.2f%%, particles %.2f%%; fwhm vs 1.665 w: %.2f%%\n", 100 * worst_frame,
              100 * worst_particles, 100 * worst_fwhm);
  EXPECT_LT(worst_frame, 0.05);
  EXPECT_LT(worst_particles, 0.05);
  EXPECT_LT(worst_fwhm, 0.10);
}

// Issue 19: erf fields through H.264, as a shear movie shows them: 45 frames
// (1.5 s at 30 fps, so a keyframe and the P-frames after it, twice) in which
// the band widens from w = 6 to 9 mm, its centre climbs from 24 to 29.5 mm
// (0.125 d a frame) and the jump grows from 10 to 20 mm of the fixed colour
// range 0..20 mm. 1600 px frames, decoded and read with each frame's own
// calibration and the video tolerance; the erf width must be within 5% and
// the centre within 0.5 mean diameters (1 mm disks) in every frame, at crf 20
// and at crf 30.
//
// Measured: 2.9% and 0.10 d at crf 20, 4.5% and 0.18 d at crf 30. What
// limits it is not the inversion but H.264's P-frames, which keep some of
// the last frame's colours, so the profile lags the field: a band moving
// 0.2 d a frame lags 0.37 d at crf 30, and a frame unrelated to the one
// before keeps a ghost of it (erf widths up to 4.5% off at crf 20, 8.9% at
// crf 30). One frame alone, a keyframe, reads within 1.2% and 0.06 d at
// crf 20 (2.7% and 0.07 d at crf 30).
TEST_F(ShearZone, ErfProfilesComeBackFromMoviesAtCrf20And30) {
  struct Field {
    double w, c, jump;
  };
  std::vector<Field> fields;
  const int n = 45;
  for (int k = 0; k < n; ++k) {
    const double s = k / (n - 1.0);
    fields.push_back({0.006 + 0.003 * s, 0.024 + 0.0055 * s, 0.010 + 0.010 * s});
  }
  for (const int crf : {20, 30}) {
    const std::string path = (fs::temp_directory_path() / ("ovaldem_erf_crf" + std::to_string(crf) + ".mp4")).string();
    std::vector<render::Metadata> meta;
    {
      std::unique_ptr<render::VideoEncoder> video;
      for (const Field& field : fields) {
        render::FigureOptions o;
        o.width = 1600;
        o.range = std::pair<double, double>{0.0, 20.0};  // mm
        const render::Figure f = render::render_figure(*renderer_, erf_specimen(field.c, field.w, field.jump), o);
        render::VideoOptions v;
        v.crf = crf;
        if (!video) video = std::make_unique<render::VideoEncoder>(path, f.image.width, f.image.height, v);
        video->add(f.image);
        meta.push_back(f.metadata);
      }
      video->finish();
    }
    double worst_width = 0.0, worst_centre = 0.0;
    const long frames = render::for_each_frame(path, [&](long k, const render::Image& image) {
      const render::PngFile frame{image, meta[static_cast<std::size_t>(k)], 0};
      render::FrameCalibration cal = render::calibrate(frame, "movie frame", {});
      cal.colour_tolerance = render::kVideoTolerance;
      const BandWidth b = measure_band(render::frame_profile(frame, cal, 0.001));
      const Field& field = fields[static_cast<std::size_t>(k)];
      worst_width = std::max(worst_width, std::abs(b.erf / field.w - 1.0));
      worst_centre = std::max(worst_centre, std::abs(b.centre - field.c) / 0.001);
      return true;
    });
    fs::remove(path);
    std::printf("crf %d: %ld frames, erf width within %.2f%%, centre within %.3f d\n", crf, frames, 100 * worst_width,
                worst_centre);
    EXPECT_EQ(frames, n);
    EXPECT_LT(worst_width, 0.05) << "crf " << crf;
    EXPECT_LT(worst_centre, 0.5) << "crf " << crf;
  }
}

TEST_F(ShearZone, FrameAndParticlesAgreeOnAShearedSpecimen) {
  solver::PreparationParams prep;
  prep.assembly.count = 300;
  prep.deposition_friction_deg = 0.0;
  solver::Specimen spec = test::cached_specimen(prep);
  solver::ShearParams sp;
  sp.final_strain = 0.10;
  solver::ShearTest test(spec.world, sp);
  while (!test.done()) test.step();
  const solver::Snapshot s = solver::make_snapshot(spec.world, &test.state(), "sheared");
  const double d = mean_diameter(s);
  const BandWidth particles = measure_band(displacement_profile(s, d));
  render::FigureOptions o;
  o.width = 1200;
  const render::Figure f = render::render_figure(*renderer_, s, o);
  const render::PngFile png = frame_of(f);
  const BandWidth frame = measure_band(render::frame_profile(png, render::calibrate(png, "sheared", {}), d));
  std::printf("widths / d, particles vs frame: fwhm %.2f vs %.2f, 10-90 %.2f vs %.2f, erf %.2f vs %.2f\n",
              particles.fwhm / d, frame.fwhm / d, particles.w10_90 / d, frame.w10_90 / d, particles.erf / d,
              frame.erf / d);
  EXPECT_NEAR(frame.fwhm, particles.fwhm, 0.5 * d);
  EXPECT_NEAR(frame.w10_90, particles.w10_90, 0.5 * d);
  EXPECT_NEAR(frame.erf, particles.erf, 0.5 * d);
}

TEST_F(ShearZone, BadFramesGiveClearErrors) {
  const solver::Snapshot s = erf_specimen(0.03, 0.006, 0.02);
  render::FigureOptions o;
  o.width = 800;
  render::Figure f = render::render_figure(*renderer_, s, o);
  // No metadata, no options.
  try {
    render::calibrate({f.image, {}, 0}, "bare.png", {});
    FAIL() << "a frame without metadata was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bare.png: no 'Quantity'"), std::string::npos) << e.what();
  }
  // Coloured by another quantity.
  o.quantity = render::Quantity::kRotation;
  const render::Figure rot = render::render_figure(*renderer_, s, o);
  try {
    render::calibrate(frame_of(rot), "rotation.png", {});
    FAIL() << "a rotation frame was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("coloured by 'rotation'"), std::string::npos) << e.what();
  }
  // Without metadata but with the calibration given, it measures.
  render::CalibrationOverrides over;
  over.colormap = "viridis";
  over.range = f.range;
  over.metres_per_pixel = std::stod(render::metadata_value(f.metadata, "MetresPerPixel"));
  over.origin_y = std::stod(render::metadata_value(f.metadata, "OriginY"));
  const render::PngFile bare{f.image, {}, 0};
  const BandWidth b = measure_band(render::frame_profile(bare, render::calibrate(bare, "bare.png", over), 0.001));
  EXPECT_NEAR(b.erf, 0.006, 0.1 * 0.006);
  // A flat profile has no band.
  EXPECT_THROW(measure_band(Profile{{0.01, 0.02, 0.03, 0.04, 0.05}, {1, 1, 1, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace ovaldem::analysis
