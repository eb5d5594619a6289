// The outputs of `ovaldem paper --quick` (run by the ctest cli.paper_quick):
// every figure decodes, the movies probe as H.264, the tables hold every case
// and field, and the JSON parses.

#include <gtest/gtest.h>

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
  const std::string json = read(kOut / "summary.json"), md = read(kOut / "summary.md");
  for (const char* c : {"monotonic-circle", "monotonic-oval", "cyclic-dense-circle", "cyclic-dense-oval",
                        "cyclic-loose-circle", "cyclic-loose-oval"}) {
    EXPECT_NE(json.find(std::string("\"case\": \"") + c + "\""), std::string::npos) << c;
    EXPECT_NE(md.find(std::string("| ") + c + " |"), std::string::npos) << c;
  }
  for (const char* field : {"\"packing_fraction\"", "\"void_ratio\"", "\"peak_friction_deg\"", "\"width_d\"",
                            "\"fwhm\"", "\"w10_90\"", "\"erf\"", "\"cycles\"", "\"peak_tau_Pa\"",
                            "\"sigma_v_end_Pa\"", "\"prepare_wall_s\"", "\"shear_wall_s\"", "\"total_wall_s\""})
    EXPECT_NE(json.find(field), std::string::npos) << field;
  // A real JSON parser (python3's) reads it and finds six cases.
  const std::string cmd = "python3 -c \"import json,sys; d=json.load(open('" + (kOut / "summary.json").string() +
                          "')); sys.exit(0 if len(d['cases']) == 6 else 1)\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace ovaldem
