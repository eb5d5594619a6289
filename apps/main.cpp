// ovaldem: 2D distinct element analysis of sand with circular and oval
// elements. Thin front end: parse, wire, report.

#include <csignal>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "apps/export/formats.hpp"
#include "render/figure.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) would kill us with SIGXFSZ mid-write and
  // leave no word; ignored, the write fails with EFBIG and the writer names
  // the file, as for a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"ovaldem " OVALDEM_VERSION
               " - 2D distinct element analysis of sand with circular and oval elements"};
  app.set_version_flag("--version", "ovaldem " OVALDEM_VERSION);
  app.require_subcommand(1);

  ovaldem::app::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand(
      "demo", "Built-in default case: monotonic shear of the paper's 1000 ovals -> movie, PNG, CSV");
  demo_cmd->add_option("--out", demo.out, "output directory")->capture_default_str();
  int threads = 0;
  auto add_threads = [](CLI::App* cmd, int& n) {
    cmd->add_option("--threads", n, "threads stepping the solver (default: the case's key, else the cores, less one for a movie; 1 below 4000 disks)")
        ->check(CLI::Range(1, 256));
  };
  add_threads(demo_cmd, demo.threads);

  std::string case_path, state_out, from_state, out_dir;
  CLI::App* prepare_cmd = app.add_subcommand(
      "prepare", "Prepare a case's specimen: free fall, settling, 1D compression to sigma_v0");
  prepare_cmd->add_option("case", case_path, "case file (TOML), e.g. apps/cases/monotonic-oval.toml")
      ->required()
      ->check(CLI::ExistingFile);
  prepare_cmd->add_option("-o,--out", state_out, "state file to write")->required();
  add_threads(prepare_cmd, threads);

  CLI::App* shear_cmd = app.add_subcommand(
      "shear", "Constant-volume simple shear of a prepared specimen (monotonic or cyclic)");
  shear_cmd->add_option("case", case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  shear_cmd->add_option("--from", from_state, "prepared specimen (from ovaldem prepare)")
      ->required()
      ->check(CLI::ExistingFile);
  shear_cmd->add_option("--out", out_dir, "output directory (default out/<case name>)");
  add_threads(shear_cmd, threads);

  CLI::App* run_cmd = app.add_subcommand("run", "Prepare and shear a case: time series, summary, states");
  run_cmd->add_option("case", case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", out_dir, "output directory (default out/<case name>)");
  add_threads(run_cmd, threads);
  bool resume = false;
  run_cmd->add_flag("--resume", resume,
                    "continue a killed run in the output directory from its newest complete state "
                    "(a complete run is left as it is)");

  const std::vector<std::string> quantities = ovaldem::render::quantity_keys();
  std::string quantity_help = "colour by: ";
  for (const std::string& q : quantities) quantity_help += (q == quantities.front() ? "" : ", ") + q;
  std::vector<std::string> formats;
  for (const auto& f : ovaldem::exports::export_formats()) formats.emplace_back(f.key);
  ovaldem::app::MovieRequest movie;
  for (CLI::App* cmd : {shear_cmd, run_cmd}) {
    cmd->add_option("--movie", movie.movie, "write a movie of the shear (H.264 MP4)");
    cmd->add_option("--frames", movie.frames_dir, "write the frames as self-describing PNGs into DIR");
    auto* strain = cmd->add_option("--every-strain", movie.every_strain, "strain between frames")
                       ->check(CLI::PositiveNumber)
                       ->capture_default_str();
    cmd->add_option("--every", movie.every_steps, "steps between frames (instead of --every-strain)")
        ->check(CLI::PositiveNumber)
        ->excludes(strain)
        ->each([&movie](const std::string&) { movie.every_strain = 0.0; });
    cmd->add_option("--color-by", movie.color_by, quantity_help)
        ->check(CLI::IsMember(quantities))
        ->capture_default_str();
    cmd->add_option("--window", movie.window, std::string("the strain window of dux and drotation (their displacement and rotation over the last WINDOW of shear strain)") + " (default: the case's output.window, 0.02)")
        ->check(CLI::Range(1e-6, 10.0));
    cmd->add_option("--colormap", movie.colormap, "viridis, coolwarm or grey (default: viridis; coolwarm for cyclic)")
        ->check(CLI::IsMember({"viridis", "coolwarm", "grey"}));
    cmd->add_option("--movie-width", movie.width, "frame width [px]")->check(CLI::Range(200, 7680))->capture_default_str();
    cmd->add_option("--fps", movie.fps, "movie frame rate")->check(CLI::Range(1, 240))->capture_default_str();
    cmd->add_option("--crf", movie.crf, "H.264 quality (lower is better)")->check(CLI::Range(0, 51))->capture_default_str();
    cmd->add_flag("--stress-panel", movie.stress_panel, "the tau-gamma curve beside the particles in each frame");
    cmd->add_flag("--band-panel", movie.band_panel, "the shear band's widths and centre against gamma beside them");
    cmd->add_flag("--forces", movie.forces, "force chains over the elements in each frame");
    cmd->add_option("--export", movie.export_dir, "export states into DIR as the shear goes (see `ovaldem export`)");
    cmd->add_option("--export-format", movie.export_format, "vtk, dump or csv")
        ->check(CLI::IsMember(formats))
        ->capture_default_str();
    cmd->add_option("--export-every-strain", movie.export_every_strain, "strain between exported states")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
  }

  ovaldem::app::RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand("render", "Render a state file to a figure-quality PNG");
  render_cmd->add_option("state", render.state, "state file (from run, prepare or shear)")
      ->required()
      ->check(CLI::ExistingFile);
  render_cmd->add_option("-o,--out", render.out, "PNG to write")->required();
  render_cmd->add_option("--color-by", render.color_by, quantity_help)
      ->check(CLI::IsMember(quantities))
      ->capture_default_str();
  render_cmd->add_option("--window", render.window, std::string("the strain window of dux and drotation (their displacement and rotation over the last WINDOW of shear strain)") + "; its start among the states beside STATE")
      ->check(CLI::Range(1e-6, 10.0))
      ->capture_default_str();
  render_cmd->add_option("--colormap", render.colormap, "viridis, coolwarm (diverging) or grey (default: coolwarm for drotation, else viridis)")
      ->check(CLI::IsMember({"viridis", "coolwarm", "grey"}));
  render_cmd->add_option("--range", render.range, "colour range LO:HI in the quantity's unit (default: the data's; symmetric about 0 for coolwarm)");
  render_cmd->add_option("--width", render.width, "image width [px]")
      ->check(CLI::Range(200, 16384))
      ->capture_default_str();
  render_cmd->add_option("--dpi", render.dpi, "resolution written to the PNG (pHYs)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  render_cmd->add_option("--title", render.title, "title (default: the state file's name)");
  render_cmd->add_flag("--arrows", render.arrows, "displacement arrows from the reference (paper Fig. 6)");
  render_cmd->add_flag("--no-outline", render.no_outline, "no element outlines");
  render_cmd->add_flag("--forces", render.forces, "force chains: segments between contacting centres, width by normal force");
  render_cmd->add_option("--force-cap", render.force_cap, "normal force [N] drawn at full width (default: 3x the mean)")
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--zoom", render.zoom, "show 1/ZOOM of the cell's width and height")
      ->check(CLI::Range(1.0, 64.0))
      ->capture_default_str();
  render_cmd->add_option("--centre,--center", render.centre_mm, "the zoomed window's centre X,Y [mm]")
      ->delimiter(',')
      ->expected(2);

  ovaldem::app::MovieCommandOptions remake;
  CLI::App* movie_cmd = app.add_subcommand("movie", "Re-render a movie from saved states (e.g. out/CASE/states)");
  movie_cmd->add_option("states", remake.states_dir, "directory of state files")->required()->check(CLI::ExistingDirectory);
  movie_cmd->add_option("-o,--out", remake.out, "MP4 to write");
  movie_cmd->add_option("--frames", remake.frames_dir, "also write the frames as PNGs into DIR");
  movie_cmd->add_option("--color-by", remake.color_by, quantity_help)
      ->check(CLI::IsMember(quantities))
      ->capture_default_str();
  movie_cmd->add_option("--window", remake.window, std::string("the strain window of dux and drotation (their displacement and rotation over the last WINDOW of shear strain)") + "; each frame's start among the earlier states")
      ->check(CLI::Range(1e-6, 10.0))
      ->capture_default_str();
  movie_cmd->add_option("--colormap", remake.colormap, "viridis, coolwarm or grey (default: coolwarm for drotation, else viridis)")
      ->check(CLI::IsMember({"viridis", "coolwarm", "grey"}));
  movie_cmd->add_option("--range", remake.range, "colour range LO:HI (default: the last state's)");
  movie_cmd->add_option("--width", remake.width, "frame width [px]")->check(CLI::Range(200, 7680))->capture_default_str();
  movie_cmd->add_option("--fps", remake.fps, "frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  movie_cmd->add_option("--crf", remake.crf, "H.264 quality")->check(CLI::Range(0, 51))->capture_default_str();
  movie_cmd->add_option("--title", remake.title, "title (default: the directory's name)");
  movie_cmd->add_flag("--arrows", remake.arrows, "displacement arrows");
  movie_cmd->add_flag("--forces", remake.forces, "force chains over the elements");
  movie_cmd->add_flag("--stress-panel", remake.stress_panel, "the tau-gamma curve beside the particles");
  movie_cmd->add_flag("--band-panel", remake.band_panel, "the shear band's widths and centre against gamma beside them");

  ovaldem::app::BandOptions band;
  ovaldem::app::ExportOptions exporting;
  CLI::App* export_cmd = app.add_subcommand("export", "Write states as VTK (ParaView), LAMMPS dump (OVITO) or CSV files");
  export_cmd->add_option("input", exporting.input, "state file, or a directory of them (e.g. out/CASE/states)")->required();
  export_cmd->add_option("--format", exporting.format, "vtk, dump or csv")->check(CLI::IsMember(formats))->capture_default_str();
  export_cmd->add_option("-o,--out", exporting.out, "directory to write into (created)")->required();

  CLI::App* band_cmd = app.add_subcommand("band", "Shear-zone width of a state, or of a frame coloured by ux, dux or drotation");
  band_cmd->add_option("input", band.input,
                       "state file, PNG frame, MP4 movie or directory of states (these two: a CSV on stdout, a row "
                       "per frame or state)")
      ->required()
      ->check(CLI::ExistingPath);
  band_cmd->add_option("--frame", band.frame, "a movie: only this frame (0-based)")->check(CLI::NonNegativeNumber);
  band_cmd->add_option("--gamma", band.gamma, "a movie: only the frame nearest this shear strain (0.1 = 10%)")
      ->check(CLI::NonNegativeNumber);
  band_cmd->add_option("--window", band.window,
                       "states: the active band, of the displacement and rotation over the last WINDOW of shear strain "
                       "(its start among the earlier states)")
      ->check(CLI::Range(1e-6, 10.0));
  auto* from_gamma = band_cmd->add_option("--from-gamma", band.from_gamma,
                                          "states with --window, or a movie: the mean and spread over the windows in "
                                          "[FROM, TO] of shear strain")
                         ->check(CLI::NonNegativeNumber);
  auto* to_gamma = band_cmd->add_option("--to-gamma", band.to_gamma, "the strain range's end (with --from-gamma)")
                       ->check(CLI::NonNegativeNumber);
  from_gamma->needs(to_gamma);
  to_gamma->needs(from_gamma);
  band_cmd->add_option("--definition", band.definition, "fwhm, 10-90, erf, rotation (with --window) or all")
      ->check(CLI::IsMember({"fwhm", "10-90", "erf", "rotation", "all"}))
      ->capture_default_str();
  band_cmd->add_option("--bin", band.bin_diameters, "profile bin height in mean diameters")
      ->check(CLI::Range(0.05, 20.0))
      ->capture_default_str();
  band_cmd->add_flag("--json", band.json, "print JSON");
  band_cmd->add_option("--plot", band.plot,
                       "write the profile u_x(y) and du_x/dy with the band marked (PNG); a movie or states: the widths and the "
                       "centre against gamma");
  band_cmd->add_option("--mean-diameter", band.mean_diameter_mm, "mean diameter [mm] (default: from the input)")
      ->check(CLI::PositiveNumber);
  band_cmd->add_option("--colormap", band.colormap, "frames without metadata: the colormap")
      ->check(CLI::IsMember({"viridis", "coolwarm", "grey"}));
  band_cmd->add_option("--range", band.range, "frames without metadata: colour range LO:HI [mm]");
  band_cmd->add_option("--metres-per-pixel", band.metres_per_pixel, "frames without metadata: scale")
      ->check(CLI::PositiveNumber);
  band_cmd->add_option("--origin-y", band.origin_y, "frames without metadata: world y of the top edge [m]")
      ->each([&band](const std::string&) { band.origin_y_set = true; });

  ovaldem::app::PlotCommandOptions plot;
  CLI::App* plot_cmd = app.add_subcommand("plot", "Stress-strain or stress-path figure from series.csv files");
  plot_cmd->add_option("series", plot.inputs, "series.csv files (from ovaldem run), or one sweep.csv with --x")
      ->required()
      ->check(CLI::ExistingFile);
  plot_cmd->add_option("--kind", plot.kind, "stress-strain (tau vs gamma) or stress-path (tau vs sigma_v)")
      ->check(CLI::IsMember({"stress-strain", "stress-path"}))
      ->capture_default_str();
  plot_cmd->add_option("--units", plot.units, "kPa or kgf/cm2")
      ->check(CLI::IsMember({"kPa", "kgf/cm2"}))
      ->capture_default_str();
  plot_cmd->add_option("-o,--out", plot.out, "PNG to write")->required();
  plot_cmd->add_option("--labels", plot.labels, "legend labels (default: the CSVs' directory names)")->delimiter(',');
  plot_cmd->add_option("--title", plot.title, "title");
  plot_cmd->add_option("--width", plot.width, "width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  plot_cmd->add_option("--height", plot.height, "height [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  auto* x_opt = plot_cmd->add_option("--x", plot.x, "sweep.csv: the parameter on the x axis (e.g. elements.flatness)");
  plot_cmd->add_option("--bars", plot.bars, "sweep.csv: bars of the 95% confidence interval of the mean (ci95) or of the rows' range")
      ->check(CLI::IsMember({"ci95", "range"}))
      ->capture_default_str();
  plot_cmd->add_option("--y", plot.y, "sweep.csv: the columns to plot (e.g. peak_friction_deg or band_10_90_d,band_erf_d)")
      ->delimiter(',')
      ->needs(x_opt);
  plot_cmd->add_option("--by", plot.by, "sweep.csv: a curve per value of this parameter")->needs(x_opt);
  plot_cmd->add_flag("--swap", plot.swap, "sweep.csv: the values across, the --x parameter up (e.g. CSR against N_L)")
      ->needs(x_opt);
  plot_cmd->add_flag("--log-x", plot.log_x, "sweep.csv: a logarithmic horizontal axis")->needs(x_opt);
  plot_cmd->add_option("--runout", plot.runout,
                       "sweep.csv: rows without a value drawn at this column's (e.g. max_cycles: not liquefied)")
      ->needs(x_opt);

  ovaldem::app::PaperOptions paper;
  CLI::App* paper_cmd = app.add_subcommand("paper", "All six cases of the paper -> figures, movies, comparison table");
  paper_cmd->add_option("--out", paper.out, "output directory")->capture_default_str();
  paper_cmd->add_flag("--quick", paper.quick, "a reduced variant (150 elements, 2% strain, 2 cycles): a few minutes");
  paper_cmd->add_option("--jobs", paper.jobs, "cases run side by side, one solver thread each (default: the cores)")
      ->check(CLI::Range(1, 64));

  ovaldem::app::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "A study of many runs (STUDY.toml: a base case and axes of case keys), here or on Slurm");
  sweep_cmd->add_option("study", sweep.study, "study file (TOML), e.g. apps/studies/shape.toml")
      ->required()
      ->check(CLI::ExistingFile);
  sweep_cmd->add_option("--out", sweep.out, "the study's directory (default out/<study name>)");
  sweep_cmd->add_option("--jobs", sweep.jobs, "runs at a time here (default: the cores / threads_per_run)")
      ->check(CLI::Range(1, 256));
  auto* status_flag = sweep_cmd->add_flag("--status", sweep.status, "show each point's state (and write manifest.json)");
  auto* collect_flag = sweep_cmd->add_flag("--collect", sweep.collect, "gather the done points into sweep.csv and sweep.md");
  auto* compare_option = sweep_cmd->add_option(
      "--compare", sweep.compare,
      "KEY=A,B: each value's difference of the means over the seeds between KEY = A and B, with its 95% interval "
      "(without KEY=A,B: the study's own `compare`)")
      ->expected(0, 1);
  sweep_cmd->add_flag("--retry-failed", sweep.retry_failed, "run the failed points again too");
  auto* slurm_flag = sweep_cmd->add_flag("--slurm", sweep.slurm, "submit the points as a Slurm job array (sbatch)");
  for (auto* extra : {sweep_cmd->add_option("--partition", sweep.partition, "Slurm partition"),
                      sweep_cmd->add_option("--time", sweep.time, "Slurm time limit per point (e.g. 1:00:00)"),
                      sweep_cmd->add_option("--cpus-per-task", sweep.cpus_per_task,
                                            "Slurm CPUs per point (default threads_per_run)")
                          ->check(CLI::Range(1, 256)),
                      sweep_cmd->add_option("--sbatch-arg", sweep.sbatch_args, "an extra #SBATCH line (repeatable)")})
    extra->needs(slurm_flag);
  std::string point_dir;
  CLI::App* point_cmd = app.add_subcommand("point", "Run (or resume) one point of a study in its directory: what the sweep's executors start");
  point_cmd->add_option("dir", point_dir, "the point's directory (out/<study>/<point>, with its case.toml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  add_threads(point_cmd, threads);
  status_flag->excludes(collect_flag)->excludes(slurm_flag);
  compare_option->excludes(status_flag)->excludes(collect_flag)->excludes(slurm_flag);

  ovaldem::app::ViewCommandOptions view;
  CLI::App* view_cmd = app.add_subcommand(
      "view", "Browser viewer: watch a case run live, or scrub saved states; renders on this machine");
  view_cmd->add_option("input", view.input, "case file (TOML: run it live) or directory of states (e.g. out/CASE/states)")
      ->required()
      ->check(CLI::ExistingPath);
  view_cmd->add_option("--port", view.port, "TCP port (0: any free one)")->check(CLI::Range(0, 65535))->capture_default_str();
  view_cmd->add_option("--host", view.host, "address to listen on (loopback by default; beyond it a token is required)")
      ->capture_default_str();
  view_cmd->add_option("--token", view.token,
                       "secret every request must show (cookie, 'Authorization: token T'); default beyond loopback: "
                       "a random one, printed in the address");
  view_cmd->add_option("--out", view.out, "outputs of a live run and movies (default out/<case> or out/view)");
  view_cmd->add_flag("--paused", view.paused, "a live case waits for Run on the page");
  add_threads(view_cmd, view.threads);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line that names the option, as every other error ("ovaldem: error: ...").
    std::fprintf(stderr, "ovaldem: error: %s (see --help)\n", e.what());
    return e.get_exit_code();
  }
  if (movie_cmd->parsed() && remake.out.empty() && remake.frames_dir.empty()) {
    std::fprintf(stderr, "ovaldem: error: movie: give --out FILE.mp4 and/or --frames DIR\n");
    return 1;
  }
  // Runs stop cleanly on SIGTERM (Slurm) and Ctrl-C; the viewer keeps its own.
  if (!view_cmd->parsed()) ovaldem::app::catch_stop_signals();
  try {
    if (demo_cmd->parsed()) return ovaldem::app::run_demo(demo);
    if (prepare_cmd->parsed()) return ovaldem::app::run_prepare(case_path, state_out, threads);
    if (shear_cmd->parsed()) return ovaldem::app::run_shear(case_path, from_state, out_dir, movie, threads);
    if (run_cmd->parsed()) return ovaldem::app::run_case(case_path, out_dir, movie, threads, resume);
    if (render_cmd->parsed()) return ovaldem::app::run_render(render);
    if (movie_cmd->parsed()) return ovaldem::app::run_movie(remake);
    if (band_cmd->parsed()) return ovaldem::app::run_band(band);
    if (export_cmd->parsed()) return ovaldem::app::run_export(exporting);
    if (plot_cmd->parsed()) return ovaldem::app::run_plot(plot);
    if (paper_cmd->parsed()) return ovaldem::app::run_paper(paper);
    if (view_cmd->parsed()) return ovaldem::app::run_view(view);
    if (sweep_cmd->parsed() && compare_option->count() > 0 && sweep.compare.empty()) sweep.compare = "study";
    if (sweep_cmd->parsed()) return ovaldem::app::run_sweep(sweep);
    if (point_cmd->parsed()) return ovaldem::app::run_study_point(point_dir, threads);
  } catch (const ovaldem::app::Interrupted& e) {
    std::fprintf(stderr, "ovaldem: stopped: %s\n", e.what());
    return ovaldem::app::kInterruptedExit;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ovaldem: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
