// SPDX-License-Identifier: MIT
#pragma once
// What the subcommands of `ovaldem` run, each from its options (the
// commands' files in apps/cli define their command-line options and call
// these; the tests call them directly).

#include <functional>
#include <optional>

#include "analysis/shear_zone.hpp"
#include "render/figure.hpp"
#include "run/run_case.hpp"
#include "solver/snapshot.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ovaldem::app {

struct DemoOptions {
  std::string out = "out/demo";
  int threads = 0;  // 0: automatic
};

// The built-in default case: the paper's monotonic simple shear of 1000
// ovals (apps/cases/monotonic-oval.toml, compiled in), full size. Writes a
// shear-band movie, the final frame as a PNG, the CSV and the summary.
int run_demo(const DemoOptions& options);

// Prepare the case's specimen (free fall, settling, compression) into a state file.
// `threads` (0: the case's) overrides the case file's key in all three.
int run_prepare(const std::string& case_path, const std::string& out_state, int threads = 0);
// Shear a prepared (or partly sheared) specimen; outputs go to out_dir
// (default out/<case name>), which may hold that specimen but no other run
// unless `existing` is Overwrite.
int run_shear(const std::string& case_path, const std::string& from_state, const std::string& out_dir,
              const MovieRequest& movie, int threads = 0, Existing existing = Existing::Refuse);
// Both. A directory that holds a run is refused, resumed (a killed run goes
// on from its newest complete state, a complete one is left) or replaced, as
// `existing` says (run/run_directory.hpp).
int run_case(const std::string& case_path, const std::string& out_dir, const MovieRequest& movie, int threads = 0,
             Existing existing = Existing::Refuse);
// The same for a loaded case (the demo).
int run_case(const Case& c, const std::string& out_dir, const MovieRequest& movie,
             Existing existing = Existing::Refuse);

struct RenderOptions {
  std::string state, out, color_by = "ux", colormap, range, title;  // colormap "": the quantity's
  double window = 0.02;  // dux, drotation: the strain window, its start among the state's sibling states
  int width = 1600, dpi = 300;
  bool arrows = false, no_outline = false, forces = false;
  double force_cap = 0.0;  // [N]; 0: automatic
  double zoom = 1.0;
  std::vector<double> centre_mm;  // empty or {x, y}
};
// A state file to a PNG figure.
int run_render(const RenderOptions& options);
// The figure of a state (options.state its file, where a strain window's
// start is found, or "" for one in memory; options.out unused).
render::Figure render_figure_of(const RenderOptions& options, Snapshot snap);
// "LO:HI" -> (LO, HI); throws std::invalid_argument naming the text.
std::pair<double, double> parse_range(const std::string& text);

struct MovieCommandOptions {
  std::string states_dir, out, frames_dir, color_by = "ux", colormap, range, title;  // colormap "": the quantity's
  double window = 0.02;  // dux, drotation: the strain window, each frame's start among the earlier states
  int width = 1280, fps = 30, crf = 20;
  bool arrows = false, stress_panel = false, band_panel = false, forces = false;
};
// Saved states (sorted by name) to a movie and/or PNG frames.
int run_movie(const MovieCommandOptions& options);
// The same without a word: the number of frames.
long make_movie(const MovieCommandOptions& options);

struct ExportOptions {
  std::string input;  // a state file or a directory of them
  std::string format = "vtk", out;
};
// States to ParaView, OVITO or pandas files (export/formats.hpp).
int run_export(const ExportOptions& options);
// The same without a word: the number of states written.
std::size_t export_states(const ExportOptions& options);

struct BandOptions {
  std::string input, definition = "all", colormap, range, plot;
  // The active band (states): over a strain window (0: the accumulated
  // displacement); the windows in [from, to] averaged (from < 0: each one).
  double window = 0.0, from_gamma = -1.0, to_gamma = -1.0;
  double bin_diameters = 1.0, metres_per_pixel = 0.0, origin_y = 0.0, mean_diameter_mm = 0.0;
  bool origin_y_set = false, json = false;
  // A movie: one frame (0-based), or the one nearest a strain; default all.
  long frame = -1;
  double gamma = -1.0;  // < 0: none
};
// Shear-zone width of a state (particles), a rendered frame (pixels), or
// every frame of a movie (MP4: a CSV of the widths and the centre against
// gamma on stdout, --plot their evolution).
int run_band(const BandOptions& options);
struct BandResult {
  analysis::BandWidth width;  // with `displacement`
  double mean_diameter = 0.0;
  std::string source;  // "particles" or "frame"
  analysis::Profile profile;
  bool displacement = false;       // false: a frame of drotation, the rotation width alone
  bool windowed = false;           // an incremental field (--window, a frame of dux or drotation)
  std::optional<double> rotation;  // the rotation width [m] (incremental fields)
};
BandResult measure_band_of(const BandOptions& options);
// The band of a state in memory (options.input its file, where a window's
// start is found, or "").
BandResult measure_band_of(const BandOptions& options, Snapshot snap);
// What `ovaldem band --json` prints: of a state file or a frame, or the
// active band over a directory of states (options.window and from_gamma given).
std::string band_json(const BandOptions& options);
// The same of a state in memory (measure_band_of's).
std::string band_json(const BandOptions& options, const Snapshot& snap);

struct PaperOptions {
  std::string out = "out/paper";
  bool quick = false;
  bool overwrite = false;  // replace the cases' runs a folder holds (else refused)
  int seeds = 1;           // specimens per case: its own seed and the seeds - 1 after it
  int jobs = 0;            // cases run side by side; 0: the machine's cores
};
// The paper's six cases, its figures and a comparison table.
int run_paper(const PaperOptions& options);

struct SweepOptions {
  std::string study, out;  // out: default out/<study name>
  int jobs = 0;            // local: runs at a time; 0: the cores / the study's threads_per_run
  bool status = false, collect = false, retry_failed = false;
  std::vector<std::string> points;  // run only these (their names); none: every point
  bool json = false;                // --status as JSON (the manifest)
  bool slurm = false;               // submit a job array instead of running here
  std::string partition, time;
  int cpus_per_task = 0;  // 0: the study's threads_per_run
  std::vector<std::string> sbatch_args;
  std::string compare;  // KEY=A,B: compare the done points (sweep_points.hpp: compare_sweep); "study": the study's
};
// A study (run/study_file.hpp): its points run here N at a time or as a
// Slurm job array; --status, --collect and --compare report on either.
int run_sweep(const SweepOptions& options);
// One point of a study, placed in `dir` by the sweep (what its executors run).
int run_study_point(const std::string& dir, int threads);

struct PlotCommandOptions {
  std::vector<std::string> inputs, labels;
  std::string kind = "stress-strain", units = "kPa", out, title;
  int width = 1200, height = 900;
  // A study's sweep.csv: a parameter column against value columns, the mean
  // and spread of the rows (seeds) at each x, a curve per value of `by`.
  std::string x, by;
  std::vector<std::string> y;
  bool swap = false;   // the values on the horizontal axis, the parameter up (CSR against N_L)
  bool log_x = false;  // a logarithmic horizontal axis
  // Rows done without a value (a run that did not liquefy) drawn at this
  // column's value instead, as run-outs (e.g. max_cycles).
  std::string runout;
  // The bars at each x: "ci95", the 95% confidence interval of the mean
  // (Student's t, run/interval.hpp; none for one row), or "range".
  std::string bars = "ci95";
};
// Stress-strain or stress-path figure of one or more series.csv files, or
// (with x) a study's results from its sweep.csv.
int run_plot(const PlotCommandOptions& options);
// The figure run_plot writes, its metadata, and what it drew ("3 series").
struct PlotFigure {
  render::Image image;
  render::Metadata metadata;
  std::string drew;
};
PlotFigure plot_figure_of(const PlotCommandOptions& options);

struct ViewCommandOptions {
  std::string input, host = "127.0.0.1", out;  // input: a case file (live) or a states directory
  std::string token;  // required of every request; empty: generated beyond loopback, none on it
  int port = 8080;
  int threads = 0;                       // a live case's solver threads (0: the case's, else automatic)
  bool paused = false;                   // a live case starts paused
  Existing existing = Existing::Refuse;  // a live case's output directory that holds a run
};
// The browser viewer (apps/view/view_server.hpp); serves until Ctrl-C.
int run_view(const ViewCommandOptions& options);

}  // namespace ovaldem::app
