// SPDX-License-Identifier: MIT
#include "run/band_measurement.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/strain_window.hpp"
#include "render/frame_band.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "run/series_csv.hpp"
#include "run/state_figure.hpp"
#include "run/state_windows.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace {

bool is_png_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char sig[8] = {};
  in.read(reinterpret_cast<char*>(sig), 8);
  return in && sig[0] == 0x89 && sig[1] == 'P' && sig[2] == 'N' && sig[3] == 'G';
}

}  // namespace

bool is_movie_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in && std::string(head + 4, 4) == "ftyp";
}

render::CalibrationOverrides calibration_overrides(const BandOptions& o) {
  render::CalibrationOverrides over;
  if (!o.colormap.empty()) over.colormap = o.colormap;
  if (!o.range.empty()) over.range = parse_range(o.range);
  if (o.metres_per_pixel > 0.0) over.metres_per_pixel = o.metres_per_pixel;
  if (o.origin_y_set) over.origin_y = o.origin_y;
  if (o.mean_diameter_mm > 0.0) over.mean_diameter = o.mean_diameter_mm * 1e-3;
  return over;
}

std::string missing_calibration_flags(const render::CalibrationOverrides& over) {
  std::vector<std::string> missing;
  if (!over.colormap) missing.push_back("--colormap");
  if (!over.range) missing.push_back("--range");
  if (!over.metres_per_pixel) missing.push_back("--metres-per-pixel");
  if (!over.origin_y) missing.push_back("--origin-y");
  if (!over.mean_diameter) missing.push_back("--mean-diameter");
  std::string out;
  for (std::size_t k = 0; k < missing.size(); ++k)
    out += (k == 0 ? "" : k + 1 == missing.size() ? " and " : ", ") + missing[k];
  return out;
}

MovieMetadata movie_metadata(const std::string& movie) {
  namespace fs = std::filesystem;
  MovieMetadata out;
  std::string table;
  for (const auto& [key, value] : render::video_tags(movie)) {
    if (key == "FramesTable")
      table = (fs::path(movie).parent_path() / value).string();
    else
      out.tags.emplace_back(key, value);
  }
  if (table.empty()) return out;
  // A killed run's movie.mp4.part has its table's .part beside it.
  if (!fs::exists(table) && fs::exists(table + ".part")) table += ".part";
  if (!fs::exists(table)) {
    std::fprintf(stderr,
                 "%s: its frame table %s is not beside it: measured with the movie's calibration, the "
                 "frames' strains unknown\n",
                 movie.c_str(), fs::path(table).filename().c_str());
    return out;
  }
  out.has_table = true;
  const TextTable t = read_csv_text(table);
  for (const auto& row : t.rows) {
    render::Metadata m;
    for (std::size_t c = 1; c < t.columns.size(); ++c) m.emplace_back(t.columns[c], row[c]);
    out.table.push_back(std::move(m));
  }
  return out;
}

analysis::WindowBand measure_frame(const render::PngFile& png, const render::FrameCalibration& cal, double bin,
                                   const analysis::BandWidth* previous) {
  analysis::WindowBand w;
  w.d = cal.mean_diameter;
  w.plate_bottom = cal.plate_bottom;
  const double gamma0 = std::atof(render::metadata_value(png.text, "WindowStartGamma").c_str());
  w.gamma0 = render::metadata_value(png.text, "WindowStartGamma").empty() ? NAN : gamma0;
  w.gamma = std::atof(render::metadata_value(png.text, "Gamma").c_str());
  const double range = (cal.range_hi - cal.range_lo) * std::abs(cal.to_si);
  try {
    const analysis::Profile p = render::frame_profile(png, cal, bin);
    if (cal.quantity == "drotation") {
      w.rotation = analysis::rotation_width(p);
    } else {
      w.band = analysis::measure_band(p, previous);
      if (std::abs(w.band->jump) < 0.02 * range) w.band.reset();
    }
  } catch (const std::invalid_argument&) {  // no band yet (a flat profile)
  }
  return w;
}

Json active_band_json(const std::optional<analysis::ActiveBand>& a, const BandOptions& o, const char* source) {
  if (!a)
    throw std::runtime_error(o.input + ": no window with a band lies in gamma " + std::to_string(o.from_gamma) + "-" +
                             std::to_string(o.to_gamma));
  Json j = {{"source", source},
            {"window", rounded(a->range.window, 6)},
            {"from_gamma", rounded(a->range.from_gamma, 6)},
            {"to_gamma", rounded(a->range.to_gamma, 6)},
            {"windows", a->windows}};
  const std::pair<const char*, const analysis::Spread*> rows[] = {
      {"centre", &a->centre}, {"fwhm", &a->fwhm}, {"10_90", &a->w10_90}, {"erf", &a->erf}, {"rotation", &a->rotation}};
  for (const auto& [key, v] : rows) {
    if (v->n == 0) continue;
    j[std::string(key) + "_d"] = rounded(v->mean, 4);
    j[std::string(key) + "_sd_d"] = rounded(v->sd, 4);
    j[std::string(key) + "_n"] = v->n;
  }
  return j;
}

Json band_result_json(const BandResult& r) {
  const double d = r.mean_diameter;
  if (!r.displacement)  // a frame of drotation
    return Json({{"source", r.source},
                 {"mean_diameter_m", rounded(d, 6)},
                 {"rotation_m", rounded(*r.rotation, 6)},
                 {"rotation_d", rounded(*r.rotation / d, 4)}});
  const analysis::BandWidth& b = r.width;
  Json j = {{"source", r.source},
            {"mean_diameter_m", rounded(d, 6)},
            {"centre_m", rounded(b.centre, 6)},
            {"jump_m", rounded(b.jump, 6)},
            {"fwhm_m", rounded(b.fwhm, 6)},
            {"fwhm_d", rounded(b.fwhm / d, 4)},
            {"w10_90_m", rounded(b.w10_90, 6)},
            {"w10_90_d", rounded(b.w10_90 / d, 4)},
            {"erf_m", rounded(b.erf, 6)},
            {"erf_d", rounded(b.erf / d, 4)}};
  if (r.rotation) {
    j["rotation_m"] = rounded(*r.rotation, 6);
    j["rotation_d"] = rounded(*r.rotation / d, 4);
  }
  return j;
}

BandResult measure_band_of(const BandOptions& o) {
  BandResult r;
  try {
    if (is_png_file(o.input)) {
      const render::PngFile png = render::read_png(o.input);
      const render::FrameCalibration cal = render::calibrate(png, o.input, calibration_overrides(o));
      r.mean_diameter = cal.mean_diameter;
      if (!(r.mean_diameter > 0.0)) throw std::runtime_error(o.input + ": no mean diameter; give --mean-diameter MM");
      r.profile = render::frame_profile(png, cal, o.bin_diameters * r.mean_diameter);
      r.source = "frame";
      r.windowed = cal.quantity != "ux";
      if (cal.quantity == "drotation") {  // the rotation width alone
        r.rotation = analysis::rotation_width(r.profile);
        return r;
      }
    } else {
      const solver::SavedState st = solver::load_state(o.input);
      if (!st.shear) throw std::runtime_error(o.input + ": the state has no shear reference (no displacements)");
      return measure_band_of(o, solver::make_snapshot(st.world, &*st.shear, ""));
    }
    r.width = analysis::measure_band(r.profile);
    r.displacement = true;
    return r;
  } catch (const std::invalid_argument& e) {  // a profile the input could not give a band of
    throw std::runtime_error(o.input + ": " + e.what());
  }
}

BandResult measure_band_of(const BandOptions& o, solver::Snapshot s) {
  const std::string name = o.input.empty() ? "the state" : o.input;
  if (!s.has_reference) throw std::runtime_error(name + ": the state has no shear reference (no displacements)");
  if (o.window > 0.0) {
    if (o.input.empty())
      throw std::invalid_argument("a window needs a state loaded from a file (its start lies beside it)");
    s = incremental_of_state(o.input, s, o.window);
  }
  BandResult r;
  r.mean_diameter = o.mean_diameter_mm > 0.0 ? o.mean_diameter_mm * 1e-3 : analysis::mean_diameter(s);
  r.source = "particles";
  r.windowed = s.window.has_value();
  try {
    r.profile = analysis::displacement_profile(s, o.bin_diameters * r.mean_diameter);
    if (r.windowed)
      r.rotation = analysis::rotation_width(analysis::rotation_profile(s, o.bin_diameters * r.mean_diameter));
    r.width = analysis::measure_band(r.profile);
  } catch (const std::invalid_argument& e) {  // a profile the state could not give a band of
    throw std::runtime_error(name + ": " + e.what());
  }
  r.displacement = true;
  return r;
}

std::string band_json(const BandOptions& o) {
  if (is_movie_file(o.input))
    throw std::invalid_argument(o.input + ": a movie's band is a table of frames (ovaldem band MOVIE)");
  if (!std::filesystem::is_directory(o.input)) return band_result_json(measure_band_of(o)).dump();
  if (!(o.window > 0.0) || o.from_gamma < 0.0)
    throw std::invalid_argument(o.input + ": a run's band is the active band: give a window and a strain range");
  return active_band_json(
             active_band_of_states(solver::state_files(o.input), {o.window, o.from_gamma, o.to_gamma}, o.bin_diameters),
             o, "particles")
      .dump();
}

std::string band_json(const BandOptions& o, const solver::Snapshot& s) {
  return band_result_json(measure_band_of(o, s)).dump();
}

}  // namespace ovaldem::run
