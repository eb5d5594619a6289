// SPDX-License-Identifier: MIT
#pragma once
// What the subcommands of `ovaldem` run, each from its options (the
// commands' files in apps/cli define their command-line options and call
// these; the tests call them directly).

#include <functional>
#include <optional>

#include "run/band_measurement.hpp"
#include "run/plot_figure.hpp"
#include "run/run_case.hpp"
#include "run/state_export.hpp"
#include "run/state_figure.hpp"
#include "run/state_movie.hpp"
#include "solver/snapshot.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ovaldem::cli {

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
              const run::MovieRequest& movie, int threads = 0, run::Existing existing = run::Existing::kRefuse);
// Both. A directory that holds a run is refused, resumed (a killed run goes
// on from its newest complete state, a complete one is left) or replaced, as
// `existing` says (run/run_directory.hpp).
int run_case(const std::string& case_path, const std::string& out_dir, const run::MovieRequest& movie, int threads = 0,
             run::Existing existing = run::Existing::kRefuse);
// The same for a loaded case (the demo).
int run_case(const run::Case& c, const std::string& out_dir, const run::MovieRequest& movie,
             run::Existing existing = run::Existing::kRefuse);

// A state file to a PNG figure.
int run_render(const run::RenderOptions& options);

// Saved states (sorted by name) to a movie and/or PNG frames.
int run_movie(const run::MovieCommandOptions& options);

// States to ParaView, OVITO or pandas files (export/formats.hpp).
int run_export(const run::ExportOptions& options);

// Shear-zone width of a state (particles), a rendered frame (pixels), or
// every frame of a movie (MP4: a CSV of the widths and the centre against
// gamma on stdout, --plot their evolution).
int run_band(const run::BandOptions& options);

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
  std::string compare;  // KEY=A,B: compare the done points (run/sweep_table.hpp: compare_sweep); "study": the study's
};
// A study (run/study_file.hpp): its points run here N at a time or as a
// Slurm job array; --status, --collect and --compare report on either.
int run_sweep(const SweepOptions& options);
// One point of a study, placed in `dir` by the sweep (what its executors run).
int run_study_point(const std::string& dir, int threads);

// Stress-strain or stress-path figure of one or more series.csv files, or
// (with x) a study's results from its sweep.csv.
int run_plot(const run::PlotCommandOptions& options);

struct ViewCommandOptions {
  std::string input, host = "127.0.0.1", out;  // input: a case file (live) or a states directory
  std::string token;  // required of every request; empty: generated beyond loopback, none on it
  int port = 8080;
  int threads = 0;                                  // a live case's solver threads (0: the case's, else automatic)
  bool paused = false;                              // a live case starts paused
  run::Existing existing = run::Existing::kRefuse;  // a live case's output directory that holds a run
};
// The browser viewer (apps/view/view_server.hpp); serves until Ctrl-C.
int run_view(const ViewCommandOptions& options);

}  // namespace ovaldem::cli
