// `ovaldem band`: the shear-zone width of a state or of a rendered frame.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "apps/commands.hpp"
#include "render/frame_band.hpp"
#include "render/plot.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::app {

namespace {

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  return in && sig[0] == 0x89 && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}

}  // namespace

BandResult measure_band_of(const BandOptions& o) {
  Profile profile;
  double d_mean = 0.0;
  std::string source;
  if (is_png(o.input)) {
    const render::PngFile png = render::read_png(o.input);
    render::CalibrationOverrides over;
    if (!o.colormap.empty()) over.colormap = o.colormap;
    if (!o.range.empty()) over.range = parse_range(o.range);
    if (o.metres_per_pixel > 0.0) over.metres_per_pixel = o.metres_per_pixel;
    if (o.origin_y_set) over.origin_y = o.origin_y;
    if (o.mean_diameter_mm > 0.0) over.mean_diameter = o.mean_diameter_mm * 1e-3;
    const render::FrameCalibration cal = render::calibrate(png, o.input, over);
    d_mean = cal.mean_diameter;
    if (!(d_mean > 0.0)) throw std::runtime_error(o.input + ": no mean diameter; give --mean-diameter MM");
    profile = render::frame_profile(png, cal, o.bin_diameters * d_mean);
    source = "frame";
  } else {
    const SavedState st = load_state(o.input);
    if (!st.shear) throw std::runtime_error(o.input + ": the state has no shear reference (no displacements)");
    const Snapshot s = make_snapshot(st.world, &*st.shear, "");
    d_mean = o.mean_diameter_mm > 0.0 ? o.mean_diameter_mm * 1e-3 : mean_diameter(s);
    profile = displacement_profile(s, o.bin_diameters * d_mean);
    source = "particles";
  }
  try {
    return {measure_band(profile), d_mean, source, profile};
  } catch (const std::invalid_argument& e) {  // a profile the input could not give a band of
    throw std::runtime_error(o.input + ": " + e.what());
  }
}

int run_band(const BandOptions& o) {
  const BandResult r = measure_band_of(o);
  const BandWidth& b = r.width;
  const Profile& profile = r.profile;
  const double d_mean = r.mean_diameter;
  const std::string& source = r.source;
  if (!o.plot.empty()) {
    // u_x(y) and du_x/dy (scaled onto the u_x axis), the band marked.
    render::Series u, slope;
    u.label = "u_x [mm]";
    slope.label = "du_x/dy (scaled)";
    const double peak = *std::max_element(b.slope.begin(), b.slope.end());
    for (std::size_t k = 0; k < profile.y.size(); ++k) {
      u.x.push_back(profile.ux[k] * 1e3);
      u.y.push_back(profile.y[k] * 1e3);
      slope.x.push_back(peak > 0.0 ? profile.ux.front() * 1e3 + b.slope[k] / peak * b.jump * 1e3 : 0.0);
      slope.y.push_back(profile.y[k] * 1e3);
    }
    render::PlotOptions p;
    p.width = 900;
    p.height = 1000;
    p.title = "shear zone (" + source + ")";
    p.x_label = "u\xe2\x82\x93 [mm]";
    p.y_label = "y [mm]";
    auto at = [&](double y) {  // u_x of the profile at height y
      for (std::size_t k = 0; k + 1 < profile.y.size(); ++k)
        if (profile.y[k] <= y && y <= profile.y[k + 1]) {
          const double t = (y - profile.y[k]) / (profile.y[k + 1] - profile.y[k]);
          return 1e3 * (profile.ux[k] + t * (profile.ux[k + 1] - profile.ux[k]));
        }
      return 1e3 * (y < profile.y.front() ? profile.ux.front() : profile.ux.back());
    };
    p.markers = {{at(b.y10), b.y10 * 1e3, "10%"}, {at(b.y90), b.y90 * 1e3, "90%"},
                 {at(b.centre), b.centre * 1e3, "centre"},
                 {at(b.fwhm_lo), b.fwhm_lo * 1e3, "half max"}, {at(b.fwhm_hi), b.fwhm_hi * 1e3, "half max"}};
    const render::Plot plot = render::draw_plot({u, slope}, p);
    render::write_png(o.plot, plot.image, {{"Software", std::string("ovaldem ") + OVALDEM_VERSION}, {"Plot", "band profile"}});
  }
  if (o.json) {
    std::printf("{\"source\": \"%s\", \"mean_diameter_m\": %.6g, \"centre_m\": %.6g, \"jump_m\": %.6g,\n"
                " \"fwhm_m\": %.6g, \"fwhm_d\": %.4g, \"w10_90_m\": %.6g, \"w10_90_d\": %.4g,"
                " \"erf_m\": %.6g, \"erf_d\": %.4g}\n",
                source.c_str(), d_mean, b.centre, b.jump, b.fwhm, b.fwhm / d_mean, b.w10_90, b.w10_90 / d_mean,
                b.erf, b.erf / d_mean);
    return 0;
  }
  std::printf("shear zone of %s (%s; %zu bins of %.2f mean diameters, d = %.3f mm)\n", o.input.c_str(),
              source.c_str(), profile.y.size(), o.bin_diameters, d_mean * 1e3);
  std::printf("  centre at y = %.2f mm, displacement jump %.2f mm\n", b.centre * 1e3, b.jump * 1e3);
  auto line = [&](const char* name, const char* what, double w) {
    std::printf("  %-6s %7.2f mm = %5.2f d   %s\n", name, w * 1e3, w / d_mean, what);
  };
  if (o.definition == "all" || o.definition == "fwhm") line("fwhm", "full width at half maximum of du_x/dy", b.fwhm);
  if (o.definition == "all" || o.definition == "10-90") line("10-90", "height of the 10%-90% rise of u_x", b.w10_90);
  if (o.definition == "all" || o.definition == "erf")
    line("erf", "w of u_x = A + B erf((y - c)/w) (fwhm = 1.665 w)", b.erf);
  if (!o.plot.empty()) std::printf("  wrote %s\n", o.plot.c_str());
  return 0;
}

}  // namespace ovaldem::app
