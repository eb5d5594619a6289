// SPDX-License-Identifier: MIT
#pragma once
// A case run end to end: its specimen prepared (or taken from a run
// directory that holds one), sheared at constant volume, and its outputs
// written (series.csv, summary.json, states, checkpoints, and the movie or
// exports a MovieRequest asks for). What the command line, the viewer, the
// sweep and `ovaldem paper` run.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "run/case_file.hpp"
#include "run/progress.hpp"
#include "run/run_directory.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"

namespace ovaldem::run {

// The CPUs a run may use, and what says so: the process's affinity mask
// (taskset, a cgroup's cpuset, Slurm's task binding), capped by
// SLURM_CPUS_PER_TASK and OMP_NUM_THREADS where they are set.
struct CpuBudget {
  int cpus = 1;
  std::string source;  // "the 2 CPUs this process may run on", "SLURM_CPUS_PER_TASK=1", ...
};
CpuBudget usable_cpus();

// How many threads step the solver, and why (summary.json's solver_threads
// and solver_threads_source).
struct ThreadChoice {
  int threads = 1;
  std::string source;
};

// The threads a run steps the solver with: the case's (or --threads), else
// the CPUs it may use, less one for a movie's render thread; but one for
// fewer than 4000 disks, whose steps are too short to share (measured
// here: 2 threads gave 0.94x the throughput of 1 on the paper's 1000-disk
// deposition and 0.96-1.05x in its shear; 1.1-1.5x at 10,000 disks and
// 1.7-1.8x from 100,000; for the paper's 1000 ovals, whose steps cost
// twice as much, 1.10x in their deposition and 1.14x in their shear:
// docs/PERFORMANCE.md "Benchmarks").
ThreadChoice solver_threads(int requested, bool movie, long elements = 1L << 40, bool ovals = true);
// The same for a case: its threads key, its element count and shape.
ThreadChoice case_threads(const Case& c, bool movie);

// What is streamed from the shear: a movie and/or a PNG sequence, and exports.
struct MovieRequest {
  std::string movie, frames_dir;
  double every_strain = 0.002;  // strain path between frames (0: use every_steps)
  long every_steps = 0;
  std::string color_by = "ux", colormap;  // colormap "": viridis, coolwarm for cyclic
  double window = 0.0;                    // dux, drotation: the strain window (0: the case's output.window)
  int width = 1280, fps = 30, crf = 20;
  bool stress_panel = false;  // tau-gamma curve beside the particles
  bool band_panel = false;    // the band's widths against gamma beside that
  bool forces = false;        // force chains over the elements
  bool wanted() const { return !movie.empty() || !frames_dir.empty(); }
  // And states exported as they go (export/formats.hpp), at their own cadence.
  std::string export_dir, export_format = "vtk";
  double export_every_strain = 0.01;
};

// What a run gives back, beside its files.
struct CaseResult {
  double packing_fraction = 0.0, void_ratio = 0.0, height = 0.0;
  double prepare_seconds = 0.0, shear_seconds = 0.0;
  long shear_steps = 0;
  int segments = 1;                              // runs of the process it took (--resume adds one)
  ThreadChoice threads;                          // the shear's solver threads
  std::optional<solver::DensitySearch> density;  // with a density target
  std::vector<solver::PreparationStage> stages;  // where the preparation's steps went (none: not known)
  solver::ShearSummary summary;
};

// Someone watching a run as it goes (the viewer). Both are called on the
// solver's thread and may block (that pauses the run) or throw (that stops
// it): `prepare` every 1000 steps of the preparation, `shear` every
// `shear_every` steps of the shear and once after the last.
struct RunWatcher {
  solver::Progress prepare;
  std::function<void(const solver::World&, const solver::ShearTest&)> shear;
  long shear_every = 1000;
  bool quiet = false;  // the run prints nothing (its caller reports)
  // Where the progress goes instead of stderr's bar, even when quiet
  // (Python's progress bars): the stage and its fraction done.
  ProgressBar::Sink progress;
};

// The case's outputs in out_dir (default out/<case name>). A directory that
// holds a run is refused, unless `existing` says (run/run_directory.hpp):
// Resume goes on from a killed run's newest complete state and leaves a
// complete one; Overwrite replaces it (and says so).
CaseResult run_case_result(const Case& c, const std::string& out_dir, const MovieRequest& movie,
                           const RunWatcher& watcher = {}, Existing existing = Existing::kRefuse);
// Its two halves, for a caller that shears one specimen in several cases
// (ovaldem paper): the case's specimen (seconds: its wall time), and the
// shear of a copy of it into out_dir (which also gets specimen.state).
solver::Specimen prepare_case(const Case& c, double& seconds, const RunWatcher& watcher = {});
CaseResult shear_case(const Case& c, const solver::Specimen& specimen, double prepare_seconds,
                      const std::string& out_dir, const MovieRequest& movie, const RunWatcher& watcher = {});
// The shear of a saved specimen (from `ovaldem prepare`, or part-sheared)
// into out_dir (default out/<case name>).
// out_dir may hold that specimen (as specimen.state) and no other run's
// outputs, unless `existing` is Overwrite.
CaseResult shear_saved(const Case& c, const std::string& from_state, const std::string& out_dir,
                       const MovieRequest& movie, Existing existing = Existing::kRefuse);
// Where a case's run writes: `out_dir`, or out/<case name> when it is "".
std::filesystem::path run_directory(const Case& c, const std::string& out_dir);
// The case file, its threads overridden by `threads` when > 0.
Case load_case_with(const std::string& path, int threads);

}  // namespace ovaldem::run
