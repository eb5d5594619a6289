// SPDX-License-Identifier: MIT
#include "apps/options/option_tables.hpp"

#include "apps/options/common_options.hpp"

namespace ovaldem::options {

void add_render_options(CLI::App& cmd, run::RenderOptions& o) {
  add_color_by_option(cmd, o.color_by);
  add_window_option(cmd, o.window, "; its start among the states beside STATE")->capture_default_str();
  add_colormap_option(cmd, o.colormap,
                      "viridis, coolwarm (diverging) or grey (default: coolwarm for drotation, else viridis)");
  cmd.add_option("--range", o.range,
                 "colour range LO:HI in the quantity's unit (default: the data's; symmetric about 0 for coolwarm)");
  cmd.add_option("--width", o.width, "image width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  cmd.add_option("--dpi", o.dpi, "resolution written to the PNG (pHYs)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd.add_option("--title", o.title, "title (default: the state file's name)");
  cmd.add_flag("--arrows", o.arrows, "displacement arrows from the reference (paper Fig. 6)");
  cmd.add_flag("--no-outline", o.no_outline, "no element outlines");
  cmd.add_flag("--forces", o.forces, "force chains: segments between contacting centres, width by normal force");
  cmd.add_option("--force-cap", o.force_cap, "normal force [N] drawn at full width (default: 3x the mean)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--zoom", o.zoom, "show 1/ZOOM of the cell's width and height")
      ->check(CLI::Range(1.0, 64.0))
      ->capture_default_str();
  cmd.add_option("--centre,--center", o.centre_mm, "the zoomed window's centre X,Y [mm]")->delimiter(',')->expected(2);
}

void add_band_options(CLI::App& cmd, run::BandOptions& o) {
  cmd.add_option("--frame", o.frame, "a movie: only this frame (0-based)")->check(CLI::NonNegativeNumber);
  cmd.add_option("--gamma", o.gamma, "a movie: only the frame nearest this shear strain (0.1 = 10%)")
      ->check(CLI::NonNegativeNumber);
  cmd.add_option("--window", o.window,
                 "states: the active band, of the displacement and rotation over the last WINDOW of shear "
                 "strain (its start among the earlier states)")
      ->check(CLI::Range(1e-6, 10.0));
  auto* from = cmd.add_option("--from-gamma", o.from_gamma,
                              "states with --window, or a movie: the mean and spread over the windows in "
                              "[FROM, TO] of shear strain")
                   ->check(CLI::NonNegativeNumber);
  auto* to = cmd.add_option("--to-gamma", o.to_gamma, "the strain range's end (with --from-gamma)")
                 ->check(CLI::NonNegativeNumber);
  from->needs(to);
  to->needs(from);
  cmd.add_option("--definition", o.definition, "fwhm, 10-90, erf, rotation (with --window) or all")
      ->check(CLI::IsMember({"fwhm", "10-90", "erf", "rotation", "all"}))
      ->capture_default_str();
  cmd.add_option("--bin", o.bin_diameters, "profile bin height in mean diameters")
      ->check(CLI::Range(0.05, 20.0))
      ->capture_default_str();
  cmd.add_flag("--json", o.json, "print JSON");
  cmd.add_option("--plot", o.plot,
                 "write the profile u_x(y) and du_x/dy with the band marked (PNG); a movie or states: the "
                 "widths and the centre against gamma");
  cmd.add_option("--mean-diameter", o.mean_diameter_mm, "mean diameter [mm] (default: from the input)")
      ->check(CLI::PositiveNumber);
  add_colormap_option(cmd, o.colormap, "frames without metadata: the colormap");
  cmd.add_option("--range", o.range, "frames without metadata: colour range LO:HI [mm]");
  cmd.add_option("--metres-per-pixel", o.metres_per_pixel, "frames without metadata: scale")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--origin-y", o.origin_y, "frames without metadata: world y of the top edge [m]")
      ->each([&o](const std::string&) { o.origin_y_set = true; });
}

void add_export_options(CLI::App& cmd, run::ExportOptions& o) {
  cmd.add_option("--format", o.format, "vtk, dump or csv")
      ->check(CLI::IsMember(export_format_keys()))
      ->capture_default_str();
}

void add_movie_options(CLI::App& cmd, run::MovieCommandOptions& o) {
  add_color_by_option(cmd, o.color_by);
  add_window_option(cmd, o.window, "; each frame's start among the earlier states")->capture_default_str();
  add_colormap_option(cmd, o.colormap, "viridis, coolwarm or grey (default: coolwarm for drotation, else viridis)");
  cmd.add_option("--range", o.range, "colour range LO:HI (default: the last state's)");
  cmd.add_option("--width", o.width, "frame width [px]")->check(CLI::Range(200, 7680))->capture_default_str();
  cmd.add_option("--fps", o.fps, "frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  cmd.add_option("--crf", o.crf, "H.264 quality")->check(CLI::Range(0, 51))->capture_default_str();
  cmd.add_option("--title", o.title, "title (default: the directory's name)");
  cmd.add_flag("--arrows", o.arrows, "displacement arrows");
  cmd.add_flag("--forces", o.forces, "force chains over the elements");
  cmd.add_flag("--stress-panel", o.stress_panel, "the tau-gamma curve beside the particles");
  cmd.add_flag("--band-panel", o.band_panel, "the shear band's widths and centre against gamma beside them");
}

void add_plot_options(CLI::App& cmd, run::PlotCommandOptions& o) {
  cmd.add_option("--kind", o.kind, "stress-strain (tau vs gamma) or stress-path (tau vs sigma_v)")
      ->check(CLI::IsMember({"stress-strain", "stress-path"}))
      ->capture_default_str();
  cmd.add_option("--units", o.units, "kPa or kgf/cm2")->check(CLI::IsMember({"kPa", "kgf/cm2"}))->capture_default_str();
  cmd.add_option("--labels", o.labels, "legend labels (default: the CSVs' directory names)")->delimiter(',');
  cmd.add_option("--title", o.title, "title");
  cmd.add_option("--width", o.width, "width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  cmd.add_option("--height", o.height, "height [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  auto* x = cmd.add_option("--x", o.x, "sweep.csv: the parameter on the x axis (e.g. elements.flatness)");
  cmd.add_option("--bars", o.bars,
                 "sweep.csv: bars of the 95% confidence interval of the mean (ci95) or of the rows' range")
      ->check(CLI::IsMember({"ci95", "range"}))
      ->capture_default_str();
  cmd.add_option("--y", o.y, "sweep.csv: the columns to plot (e.g. peak_friction_deg or band_10_90_d,band_erf_d)")
      ->delimiter(',')
      ->needs(x);
  cmd.add_option("--by", o.by, "sweep.csv: a curve per value of this parameter, or per combination of several (A,B)")
      ->needs(x);
  cmd.add_flag("--swap", o.swap, "sweep.csv: the values across, the --x parameter up (e.g. CSR against N_L)")->needs(x);
  cmd.add_flag("--log-x", o.log_x, "sweep.csv: a logarithmic horizontal axis")->needs(x);
  cmd.add_option("--runout", o.runout,
                 "sweep.csv: rows without a value drawn at this column's (e.g. max_cycles: not liquefied)")
      ->needs(x);
  cmd.add_option("--levels", o.levels,
                 "sweep.csv: KEY=A,B,...: the rows with these values of KEY as horizontal levels, their mean and "
                 "95% interval across the figure (e.g. elements.flatness=0.8,0.5 beside disks against mu_r)")
      ->needs(x);
  cmd.add_option("--x-label", o.x_label, "sweep.csv: the horizontal axis's name (default: its column's label)")
      ->needs(x);
  cmd.add_option("--y-label", o.y_label, "sweep.csv: the vertical axis's name (default: its columns' label)")->needs(x);
}

}  // namespace ovaldem::options
