// SPDX-License-Identifier: MIT
// Movies: H.264 MP4 with the right frames, size and duration; frames that
// match the PNGs; a killed run leaves a playable file; the threaded sink
// neither deadlocks nor drops frames.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/movie_sink.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "solver/snapshot_sink.hpp"
#include "synthetic_snapshot.hpp"

namespace ovaldem::render {
namespace {

namespace fs = std::filesystem;

// A synthetic specimen whose elements slide by `shift` of the cell.
solver::Snapshot frame_snapshot(double shift) {
  solver::Snapshot s = test::empty_cell(0.08, 0.04, "movie test");
  for (int k = 0; k < 60; ++k) {
    const double x = std::fmod(0.004 + 0.0125 * (k % 6) + shift * 0.08 * (k / 6) / 10.0, 0.08);
    test::add_element(s, x, 0.003 + 0.0037 * (k / 6), 0.3 * k, 2.1e-3, 1.05e-3, shift * 0.008 * (k / 6) / 10.0);
  }
  return s;
}

FigureOptions movie_figure() {
  FigureOptions o;
  o.width = 640;
  o.range = std::pair<double, double>{0.0, 8.0};
  return o;
}

double psnr(const Image& a, const Image& b) {
  double se = 0.0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = static_cast<double>(a.rgb[i]) - b.rgb[i];
    se += d * d;
  }
  const double mse = se / static_cast<double>(a.rgb.size());
  return 10.0 * std::log10(255.0 * 255.0 / std::max(mse, 1e-12));
}

TEST(Video, MovieHasTheFramesSizeAndDurationAndMatchesThePngs) {
  const std::string path = (fs::temp_directory_path() / "ovaldem_test.mp4").string();
  MovieOptions o;
  o.movie = path;
  o.figure = movie_figure();
  o.video.fps = 10;
  MovieSink sink(o);
  for (int k = 0; k < 25; ++k) sink.consume(frame_snapshot(k / 25.0));
  sink.close();
  EXPECT_FALSE(fs::exists(path + ".part"));
  const VideoInfo info = probe_video(path);
  std::printf("%s %d x %d, %ld frames, %.3f s\n", info.codec.c_str(), info.width, info.height, info.frames,
              info.duration);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.frames, 25);  // the last frame is not lost
  EXPECT_NEAR(info.duration, 2.5, 1e-6);
  EXPECT_EQ(info.width, 640);

  GlContext gl;
  EllipseRenderer renderer(gl);
  // The movie describes itself (issue 19): the container carries the first
  // frame's calibration, the sidecar every frame's metadata as its PNG has it.
  const Figure first = render_figure(renderer, frame_snapshot(0.0), movie_figure());
  auto tag = [&](const std::string& key) {
    for (const auto& [k, v] : info.tags)
      if (k == key) return v;
    return std::string("(absent)");
  };
  for (const char* key : {"Colormap", "RangeLow", "RangeHigh", "MetresPerPixel", "OriginX", "OriginY", "PlateBottom",
                          "PlateTop", "MeanDiameter", "Case", "Quantity", "CellPixels"})
    EXPECT_EQ(tag(key), metadata_value(first.metadata, key)) << key;
  EXPECT_EQ(tag("Step"), "(absent)");  // per frame: in the sidecar
  EXPECT_EQ(tag("FramesTable"), "ovaldem_test.mp4.frames.csv");
  std::ifstream table(path + ".frames.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(table, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 26u);  // the header and a row per frame
  EXPECT_FALSE(fs::exists(path + ".frames.csv.part"));
  for (long k : {0L, 12L, 24L}) {
    const Figure fig = render_figure(renderer, frame_snapshot(k / 25.0), movie_figure());
    std::string expected = std::to_string(k);
    for (const auto& [key, value] : fig.metadata) expected += "," + value;
    EXPECT_EQ(rows[static_cast<std::size_t>(k) + 1], expected) << "frame " << k;
    const Image decoded = decode_frame(path, k);
    ASSERT_EQ(decoded.width, fig.image.width);
    ASSERT_EQ(decoded.height, fig.image.height);
    const double db = psnr(decoded, fig.image);
    std::printf("frame %ld: PSNR %.1f dB against the PNG rendering\n", k, db);
    EXPECT_GE(db, 35.0);
  }
  fs::remove(path);
  fs::remove(path + ".frames.csv");
}

// Run in a fresh process (forking a process that has used llvmpipe's
// threads is not safe): encode 60 frames at 10 fps, then die by SIGKILL
// without finishing. Skipped unless the parent test asks for it.
TEST(VideoChild, EncodeThenDie) {
  const char* path = std::getenv("OVALDEM_KILLED_MOVIE");
  if (!path) GTEST_SKIP() << "run by Video.KilledRunLeavesAPlayableFile";
  GlContext gl;
  EllipseRenderer renderer(gl);
  VideoOptions vo;
  vo.fps = 10;
  const Figure first = render_figure(renderer, frame_snapshot(0.0), movie_figure());
  VideoEncoder video(path, first.image.width, first.image.height, vo);
  for (int k = 0; k < 60; ++k) video.add(render_figure(renderer, frame_snapshot(k / 60.0), movie_figure()).image);
  raise(SIGKILL);
}

TEST(Video, KilledRunLeavesAPlayableFile) {
  const std::string path = (fs::temp_directory_path() / "ovaldem_killed.mp4").string();
  fs::remove(path + ".part");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    setenv("OVALDEM_KILLED_MOVIE", path.c_str(), 1);
    execl("/proc/self/exe", "test_render", "--gtest_filter=VideoChild.EncodeThenDie", nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child did not die by a signal";
  ASSERT_FALSE(fs::exists(path));                      // no finished file passed off as complete
  const VideoInfo info = probe_video(path + ".part");  // but what was written plays
  std::printf("killed after 60 frames: the .part file decodes %ld frames\n", info.frames);
  EXPECT_GE(info.frames, 30);
  fs::remove(path + ".part");
}

// A sink that is slow and records what it got.
struct SlowSink : solver::SnapshotSink {
  std::vector<long>* seen;
  explicit SlowSink(std::vector<long>* s) : seen(s) {}
  void consume(const solver::Snapshot& s) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    seen->push_back(s.step);
  }
};

TEST(Video, SlowSinkNeitherDeadlocksNorDropsFrames) {
  std::vector<long> seen;
  {
    solver::AsyncSink sink(std::make_unique<SlowSink>(&seen), 2);
    solver::Snapshot s;
    for (long k = 0; k < 60; ++k) {
      s.step = k;
      sink.consume(s);  // blocks while two are queued
    }
    sink.close();
  }
  ASSERT_EQ(seen.size(), 60u);
  for (long k = 0; k < 60; ++k) EXPECT_EQ(seen[static_cast<std::size_t>(k)], k);
}

TEST(Video, StressPanelSitsBesideTheParticles) {
  const std::string path = (fs::temp_directory_path() / "ovaldem_panel.mp4").string();
  MovieOptions o;
  o.movie = path;
  o.figure = movie_figure();
  o.stress_panel = true;
  MovieSink sink(o);
  for (int k = 0; k < 5; ++k) {
    solver::Snapshot s = frame_snapshot(k / 5.0);
    s.gamma = 0.01 * k;
    s.tau = 1e3 * k;
    sink.consume(s);
  }
  sink.close();
  const VideoInfo info = probe_video(path);
  GlContext gl;
  EllipseRenderer renderer(gl);
  const Figure alone = render_figure(renderer, frame_snapshot(0.0), movie_figure());
  EXPECT_EQ(info.frames, 5);
  EXPECT_EQ(info.height, alone.image.height);
  EXPECT_EQ(info.width, alone.image.width + (static_cast<int>(0.8 * alone.image.height) / 2) * 2);
  fs::remove(path);
}

struct FailingSink : solver::SnapshotSink {
  void consume(const solver::Snapshot&) override { throw std::runtime_error("disk full"); }
};

TEST(Video, ErrorsOfTheWorkerReachTheSolver) {
  solver::AsyncSink sink(std::make_unique<FailingSink>(), 2);
  solver::Snapshot s;
  EXPECT_THROW(
      {
        for (int k = 0; k < 10; ++k) sink.consume(s);
        sink.close();
      },
      std::runtime_error);
}

}  // namespace
}  // namespace ovaldem::render
