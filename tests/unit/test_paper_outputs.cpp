// SPDX-License-Identifier: MIT
// The outputs of `ovaldem paper --quick --seeds 2` (run by the ctest
// cli.paper_quick): every figure decodes, the movies probe as H.264, the
// tables hold every case and field, the JSON parses, and the numbers over
// the seeds are the mean and 95% interval of each seed's own run.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/png_io.hpp"
#include "render/video_encoder.hpp"

namespace ovaldem::solver {
namespace {

namespace fs = std::filesystem;
const fs::path kOut = OVALDEM_PAPER_OUT;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PaperQuick, EveryFigureDecodes) {
  int figures = 0;
  for (const char* f : {"fig5a", "fig5b", "fig6-monotonic-circle", "fig6-monotonic-oval", "fig8a", "fig8b", "fig9a",
                        "fig9b", "fig10a", "fig10b", "fig11a", "fig11b"}) {
    const render::PngFile png = render::read_png((kOut / "figures" / (std::string(f) + ".png")).string());
    EXPECT_GT(png.image.width, 200) << f;
    EXPECT_EQ(png.dpi, 300) << f;
    ++figures;
  }
  EXPECT_EQ(figures, 12);
}

TEST(PaperQuick, MoviesAreH264) {
  for (const char* m : {"monotonic-circle.mp4", "monotonic-oval.mp4"}) {
    const render::VideoInfo v = render::probe_video((kOut / m).string());
    EXPECT_EQ(v.codec, "h264") << m;
    EXPECT_GE(v.frames, 5) << m;
    EXPECT_EQ(v.width % 2, 0) << m;
  }
}

TEST(PaperQuick, TablesHoldEveryCaseAndField) {
  const nlohmann::json j = nlohmann::json::parse(read(kOut / "summary.json"));
  const std::string md = read(kOut / "summary.md");
  const char* cases[] = {"monotonic-circle",  "monotonic-oval",      "cyclic-dense-circle",
                         "cyclic-dense-oval", "cyclic-loose-circle", "cyclic-loose-oval"};
  ASSERT_EQ(j["cases"].size(), 6u);
  EXPECT_EQ(j["quick"], true);
  EXPECT_GT(j["total_wall_s"].get<double>(), 0.0);
  for (std::size_t k = 0; k < 6; ++k) {
    const nlohmann::json& c = j["cases"][k];
    EXPECT_EQ(c["case"], cases[k]);
    EXPECT_NE(md.find(std::string("| ") + cases[k] + " |"), std::string::npos) << cases[k];
    for (const char* key : {"packing_fraction", "void_ratio", "prepare_wall_s", "shear_wall_s"})
      EXPECT_TRUE(c[key].is_number()) << cases[k] << " " << key;
    if (k < 2) {  // monotonic: friction and the three widths from particles and frame
      EXPECT_TRUE(c["peak_friction_deg"].is_number()) << cases[k];
      for (const char* from : {"particles", "frame"})
        for (const char* w : {"fwhm", "w10_90", "erf"}) EXPECT_TRUE(c["width_d"][from][w].is_number()) << from << w;
    } else {  // cyclic: a peak and an end stress per cycle
      ASSERT_GE(c["cycles"].size(), 1u) << cases[k];
      EXPECT_TRUE(c["cycles"][0]["peak_tau_Pa"].is_number());
      EXPECT_TRUE(c["cycles"][0]["sigma_v_end_Pa"].is_number());
    }
  }
  EXPECT_NE(md.find("Written by `ovaldem paper --quick --seeds 2` with ovaldem "), std::string::npos);
  // Python's json module, strict about NaN and Infinity, reads it too.
  const std::string cmd =
      "python3 -c \"import json,sys; d=json.load(open('" + (kOut / "summary.json").string() +
      "'), parse_constant=lambda c: sys.exit('not JSON: ' + c)); sys.exit(0 if len(d['cases']) == 6 else 1)\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// Each case's mean and interval over seeds 1 and 2, from the summary.json
// each seed's run wrote itself: mean (a + b) / 2, and the half-width of the
// 95% interval t(0.975, 1) s / sqrt(2) = 12.7062047 |a - b| / 2.
TEST(PaperQuick, OverSeedsIsTheMeanAndIntervalOfEachSeedsOwnRun) {
  const nlohmann::json j = nlohmann::json::parse(read(kOut / "summary.json"));
  ASSERT_EQ(j["seeds"], 2);
  ASSERT_EQ(j["over_seeds"].size(), 6u);
  ASSERT_EQ(j["other_seeds"].size(), 6u);
  for (const nlohmann::json& s : j["over_seeds"]) {
    const std::string name = s["case"];
    EXPECT_EQ(s["seeds"], nlohmann::json::array({1, 2})) << name;
    const nlohmann::json a = nlohmann::json::parse(read(kOut / name / "summary.json"));
    const nlohmann::json b = nlohmann::json::parse(read(kOut / "seed2" / name / "summary.json"));
    std::vector<const char*> keys = {"packing_fraction", "void_ratio"};
    if (name.rfind("monotonic", 0) == 0) keys.insert(keys.end(), {"peak_friction_deg", "large_strain_friction_deg"});
    for (const char* key : keys) {
      const double x = a[key], y = b[key];
      EXPECT_NE(x, y) << name << " " << key << ": two seeds, two specimens";
      EXPECT_NEAR(s[key]["mean"].get<double>(), (x + y) / 2, 1e-5 * std::abs(x + y)) << name << " " << key;
      EXPECT_NEAR(s[key]["half_width_95"].get<double>(), 12.7062047 * std::abs(x - y) / 2, 1e-5 * std::abs(x - y) * 7)
          << name << " " << key;
    }
  }
}

}  // namespace
}  // namespace ovaldem::solver
