// SPDX-License-Identifier: MIT
// `ovaldem band`: the shear-zone width of a state or of a rendered frame.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "analysis/active_band.hpp"
#include "analysis/strain_window.hpp"
#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/option_tables.hpp"
#include "render/band_history.hpp"
#include "render/frame_band.hpp"
#include "render/plot.hpp"
#include "render/png_io.hpp"
#include "render/video_encoder.hpp"
#include "run/json_file.hpp"
#include "run/series_csv.hpp"
#include "run/state_windows.hpp"
#include "solver/provenance.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::cli {

namespace {

// The band's evolution as CSV (movies and states alike): the centre above
// the bottom plate, the widths and the displacement jump in mean diameters;
// of an incremental field, the strain its window starts at and the
// rotation width (analysis/shear_zone.hpp, (d)).
constexpr const char* kBandCsvHeader = "frame,step,gamma,centre_d,fwhm_d,w10_90_d,erf_d,jump_d,gamma0,rotation_d\n";

// One row (a frame or a state); empty widths where there is no band yet.
void print_band_row(long k, const std::string& step, double gamma, const analysis::WindowBand& w, bool windowed) {
  std::printf("%ld,%s,", k, step.c_str());
  if (std::isfinite(gamma)) std::printf("%.6g", gamma);
  const double d = w.d;
  if (const std::optional<analysis::BandWidth>& b = w.band)
    std::printf(",%.4g,%.4g,%.4g,%.4g,%.4g,", (b->centre - w.plate_bottom) / d, b->fwhm / d, b->w10_90 / d, b->erf / d,
                b->jump / d);
  else
    std::printf(",,,,,,");
  if (windowed && std::isfinite(w.gamma0)) std::printf("%.6g", w.gamma0);
  std::printf(",");
  if (w.rotation) std::printf("%.4g", *w.rotation / d);
  std::printf("\n");
}

// The active band over the windows of a strain range, as text or JSON.
void print_active_band(const std::optional<analysis::ActiveBand>& a, const run::BandOptions& o, const char* source) {
  const run::Json j = run::active_band_json(a, o, source);
  if (o.json) {
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf(
      "active band of %s (%s): %d windows of %.3g strain in gamma %.3g-%.3g, mean +- standard deviation "
      "over them, in mean diameters\n",
      o.input.c_str(), source, a->windows, a->range.window, a->range.from_gamma, a->range.to_gamma);
  const std::pair<const char*, const analysis::Spread*> rows[] = {
      {"centre", &a->centre}, {"fwhm", &a->fwhm}, {"10_90", &a->w10_90}, {"erf", &a->erf}, {"rotation", &a->rotation}};
  const char* what[] = {"centre above the bottom plate", "full width at half maximum of d(du_x)/dy",
                        "height of the 10%-90% rise of du_x", "w of du_x = A + B erf((y - c)/w)",
                        "standard deviation of the band of |d theta| over its background"};
  for (std::size_t k = 0; k < 5; ++k)
    if (rows[k].second->n > 0)
      std::printf("  %-8s %6.2f +- %5.2f d   %s\n", rows[k].first, rows[k].second->mean, rows[k].second->sd, what[k]);
}

void plot_band_history(const render::BandHistory& h, const run::BandOptions& o, bool gamma_known, const char* what) {
  if (h.fwhm.x.size() < 2) throw std::runtime_error(o.input + ": fewer than two " + what + " with a band to plot");
  render::PlotOptions p;
  p.title = std::string("shear zone over the ") + (std::string(what) == "frames" ? "movie" : "states") + " (" +
            std::filesystem::path(o.input).filename().string() + ")";
  p.x_label = gamma_known ? "\xce\xb3 [%]" : "frame";
  render::write_png(o.plot, render::draw_band_history(h, p).image,
                    {{"Software", solver::software_name()}, {"Plot", "band evolution"}});
  std::fprintf(stderr, "wrote %s (%zu %s with a band)\n", o.plot.c_str(), h.fwhm.x.size(), what);
}

// The band's evolution over a movie's frames: a CSV row per frame measured,
// or with --from-gamma the active band over the frames' windows in the range.
int run_band_movie(const run::BandOptions& o) {
  const render::CalibrationOverrides over = run::calibration_overrides(o);
  const run::MovieMetadata movie = run::movie_metadata(o.input);
  const std::vector<render::Metadata>& meta = movie.table;
  const bool from_table = movie.has_table;
  const std::string missing = run::missing_calibration_flags(over);
  if (!movie.calibrated() && !missing.empty())
    throw std::runtime_error(o.input +
                             ": no calibration in the movie (made by another program, or by an older "
                             "ovaldem: re-render that with `ovaldem movie STATES`); give " +
                             missing);
  auto gamma_of = [&](long k) {
    return from_table && k < static_cast<long>(meta.size())
               ? std::atof(render::metadata_value(meta[static_cast<std::size_t>(k)], "Gamma").c_str())
               : NAN;
  };
  const bool averaged = o.from_gamma >= 0.0;
  if (averaged && !from_table) throw std::runtime_error(o.input + ": --from-gamma needs the movie's frame table");
  long chosen = o.frame;
  if (o.gamma >= 0.0) {  // the frame nearest that strain
    if (!from_table) throw std::runtime_error(o.input + ": --gamma needs the movie's frame table");
    chosen = 0;
    for (long k = 1; k < static_cast<long>(meta.size()); ++k)
      if (std::abs(gamma_of(k) - o.gamma) < std::abs(gamma_of(chosen) - o.gamma)) chosen = k;
  }
  const bool windowed =
      !render::metadata_value(from_table && !meta.empty() ? meta.front() : movie.tags, "WindowStrain").empty();
  if (averaged && !windowed)
    throw std::runtime_error(o.input +
                             ": --from-gamma needs a movie of an incremental field (--color-by dux or drotation)");
  std::optional<analysis::ActiveBandMeter> meter;
  if (averaged) {
    const double window = std::atof(render::metadata_value(meta.front(), "WindowStrain").c_str());
    meter.emplace(analysis::ActiveBandRange{window, o.from_gamma, o.to_gamma}, o.bin_diameters);
  }
  render::BandHistory history;
  std::optional<analysis::BandWidth> previous;  // the band is tracked from frame to frame
  long coarse = 0;                              // frames whose jump spans under 10% of the colour range
  double coarse_gamma = 0.0;
  if (!averaged) std::printf("%s", kBandCsvHeader);
  const long frames = render::for_each_frame(o.input, [&](long k, const render::Image& image) {
    if (chosen >= 0 && k != chosen) return k < chosen;
    if (from_table && k >= static_cast<long>(meta.size()))
      throw std::runtime_error(o.input + ": frame " + std::to_string(k) + " has no row in the frame table");
    render::PngFile png;
    png.image = image;
    png.text = from_table ? meta[static_cast<std::size_t>(k)] : movie.tags;
    const std::string name = o.input + " frame " + std::to_string(k);
    render::FrameCalibration cal = render::calibrate(png, name, over);
    cal.colour_tolerance = render::kVideoTolerance;
    const double d = cal.mean_diameter;
    if (!(d > 0.0)) throw std::runtime_error(name + ": no mean diameter; give --mean-diameter MM");
    const double g = gamma_of(k);
    analysis::WindowBand w = run::measure_frame(png, cal, o.bin_diameters * d, previous ? &*previous : nullptr);
    w.gamma = g;
    if (w.band) previous = w.band;
    const std::optional<analysis::BandWidth>& b = w.band;
    if (b && std::abs(b->jump) < 0.1 * (cal.range_hi - cal.range_lo) * std::abs(cal.to_si)) {
      ++coarse;
      coarse_gamma = std::max(coarse_gamma, g);
    }
    if (meter) {
      if (w.band || w.rotation) meter->record(w);
    } else {
      print_band_row(k, from_table ? render::metadata_value(png.text, "Step") : "", g, w, windowed);
    }
    if (b) history.add(std::isfinite(g) ? 100.0 * g : static_cast<double>(k), *b, cal.plate_bottom, d);
    return chosen < 0;
  });
  if (chosen >= frames)
    throw std::runtime_error(o.input + " has " + std::to_string(frames) + " frames, not frame " +
                             std::to_string(chosen));
  if (from_table && chosen < 0 && frames < static_cast<long>(meta.size()))
    std::fprintf(stderr, "%s: cut short (a killed run's?): %ld of the %zu frames in its table decode\n",
                 o.input.c_str(), frames, meta.size());
  // One colour range for a whole movie (the last state's) leaves the first
  // sheared frames a few of its 256 levels: the demo's, at 3-10% of the
  // range, were off the same state's PNG by up to 1.8 d (docs/shear-band.md). An
  // incremental field's range is its window's: never coarse.
  if (coarse > 0) {
    char upto[64] = "";
    if (from_table) std::snprintf(upto, sizeof upto, " (up to gamma %.3g%%)", 100.0 * coarse_gamma);
    std::fprintf(stderr,
                 "%s: %ld frame%s%s %s a displacement jump under 10%% of the colour range: widths resting on a "
                 "few of its colours, uncertain by a diameter or two (the states give them: ovaldem band STATES_DIR; "
                 "or a movie of --color-by dux)\n",
                 o.input.c_str(), coarse, coarse == 1 ? "" : "s", upto, coarse == 1 ? "has" : "have");
  }
  if (meter) print_active_band(meter->result(), o, "frames");
  if (!o.plot.empty()) plot_band_history(history, o, from_table, "frames");
  return 0;
}

// The band's evolution over a states directory, from the particles (as
// `ovaldem band STATE` for each): the movie's CSV, the step and strain
// from the states. With --window, the active band of each state's window
// (tracked), or with --from-gamma its mean and spread over the windows in
// the range.
int run_band_states(const run::BandOptions& o) {
  const std::vector<std::string> files = solver::state_files(o.input);
  if (o.window > 0.0 && o.from_gamma >= 0.0) {
    print_active_band(run::active_band_of_states(files, {o.window, o.from_gamma, o.to_gamma}, o.bin_diameters), o,
                      "particles");
    return 0;
  }
  if (o.from_gamma >= 0.0) throw std::runtime_error(o.input + ": --from-gamma needs --window (the active band)");
  std::optional<analysis::WindowHistory> windows;
  std::optional<analysis::ActiveBandMeter> meter;  // tracks the band from window to window
  if (o.window > 0.0) {
    windows.emplace(o.window);
    meter.emplace(analysis::ActiveBandRange{o.window, 0.0, 1e9}, o.bin_diameters);
  }
  render::BandHistory history;
  std::printf("%s", kBandCsvHeader);
  long k = 0;
  for (const std::string& path : files) {
    const solver::SavedState st = solver::load_state(path);
    solver::Snapshot s = solver::make_snapshot(st.world, st.shear ? &*st.shear : nullptr, "");
    const double d = o.mean_diameter_mm > 0.0 ? o.mean_diameter_mm * 1e-3 : analysis::mean_diameter(s);
    analysis::WindowBand w;
    w.gamma = s.gamma;
    w.gamma0 = NAN;
    w.d = d;
    w.plate_bottom = s.y_bottom;
    if (windows && s.has_reference) {
      s = windows->next(s, std::filesystem::path(path).filename().string());
      w.gamma0 = s.window->gamma0;
      if (const std::optional<analysis::WindowBand> m = meter->add(s)) {
        w.band = m->band;
        w.rotation = m->rotation;
      }
    } else if (!windows) {
      w.band = analysis::snapshot_band(s, o.bin_diameters);
    }
    print_band_row(k++, std::to_string(s.step), s.gamma, w, windows.has_value());
    if (w.band) history.add(100.0 * s.gamma, *w.band, s.y_bottom, d);
  }
  if (!o.plot.empty()) plot_band_history(history, o, true, "states");
  return 0;
}

}  // namespace

int run_band(const run::BandOptions& o) {
  if (std::filesystem::is_directory(o.input)) return run_band_states(o);
  if (run::is_movie_file(o.input)) return run_band_movie(o);
  const run::BandResult r = run::measure_band_of(o);
  if (!r.displacement) {  // a frame of drotation
    if (o.json)
      std::printf("%s\n", run::band_result_json(r).dump().c_str());
    else
      std::printf(
          "rotation band of %s (%s; d = %.3f mm)\n  rotation %7.2f mm = %5.2f d   standard deviation of the "
          "band of |d theta| over its background\n",
          o.input.c_str(), r.source.c_str(), r.mean_diameter * 1e3, *r.rotation * 1e3, *r.rotation / r.mean_diameter);
    return 0;
  }
  const analysis::BandWidth& b = r.width;
  const analysis::Profile& profile = r.profile;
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
    p.markers = {{at(b.y10), b.y10 * 1e3, "10%"},
                 {at(b.y90), b.y90 * 1e3, "90%"},
                 {at(b.centre), b.centre * 1e3, "centre"},
                 {at(b.fwhm_lo), b.fwhm_lo * 1e3, "half max"},
                 {at(b.fwhm_hi), b.fwhm_hi * 1e3, "half max"}};
    const render::Plot plot = render::draw_plot({u, slope}, p);
    render::write_png(o.plot, plot.image, {{"Software", solver::software_name()}, {"Plot", "band profile"}});
  }
  if (o.json) {
    std::printf("%s\n", run::band_result_json(r).dump().c_str());
    return 0;
  }
  std::printf("%s of %s (%s; %zu bins of %.2f mean diameters, d = %.3f mm)\n",
              r.windowed ? "active shear band" : "shear zone", o.input.c_str(), source.c_str(), profile.y.size(),
              o.bin_diameters, d_mean * 1e3);
  std::printf("  centre at y = %.2f mm, displacement jump %.2f mm\n", b.centre * 1e3, b.jump * 1e3);
  auto line = [&](const char* name, const char* what, double w) {
    std::printf("  %-6s %7.2f mm = %5.2f d   %s\n", name, w * 1e3, w / d_mean, what);
  };
  if (o.definition == "all" || o.definition == "fwhm") line("fwhm", "full width at half maximum of du_x/dy", b.fwhm);
  if (o.definition == "all" || o.definition == "10-90") line("10-90", "height of the 10%-90% rise of u_x", b.w10_90);
  if (o.definition == "all" || o.definition == "erf")
    line("erf", "w of u_x = A + B erf((y - c)/w) (fwhm = 1.665 w)", b.erf);
  if (r.rotation && (o.definition == "all" || o.definition == "rotation"))
    line("rotation", "standard deviation of the band of |d theta| over its background", *r.rotation);
  if (!o.plot.empty()) std::printf("  wrote %s\n", o.plot.c_str());
  return 0;
}

Command band_command() {
  return {"band", "Shear-zone width of a state, or of a frame coloured by ux, dux or drotation", [](CLI::App& cmd) {
            auto o = std::make_shared<run::BandOptions>();
            cmd.add_option("input", o->input,
                           "state file, PNG frame, MP4 movie or directory of states (these two: a CSV on stdout, a "
                           "row per frame or state)")
                ->required()
                ->check(CLI::ExistingPath);
            options::add_band_options(cmd, *o);
            return [o] { return run_band(*o); };
          }};
}

}  // namespace ovaldem::cli
