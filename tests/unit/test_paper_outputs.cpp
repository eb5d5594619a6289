// The outputs of `ovaldem paper --quick` (run by the ctest cli.paper_quick):
// every figure decodes, the movies probe as H.264, the tables hold every case
// and field, and the JSON parses.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/png_io.hpp"
#include "render/video_encoder.hpp"

namespace ovaldem {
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
  const char* cases[] = {"monotonic-circle",   "monotonic-oval",    "cyclic-dense-circle",
                         "cyclic-dense-oval",  "cyclic-loose-circle", "cyclic-loose-oval"};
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
  // Python's json module, strict about NaN and Infinity, reads it too.
  const std::string cmd = "python3 -c \"import json,sys; d=json.load(open('" + (kOut / "summary.json").string() +
                          "'), parse_constant=lambda c: sys.exit('not JSON: ' + c)); sys.exit(0 if len(d['cases']) == 6 else 1)\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace ovaldem
