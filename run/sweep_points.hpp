// SPDX-License-Identifier: MIT
#pragma once
// The points of a study on disk: out/<study>/<point>/ holds a run (see
// run/run_directory.hpp) and two markers, `running` (host, pid and Slurm
// task of the process working on it) and `error.txt` (why it failed). A
// point's state is read from its directory, never remembered elsewhere, so
// the local executor, Slurm tasks and --status agree, and a study killed
// at any moment is resumed by running it again.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "run/json_file.hpp"
#include "run/study_file.hpp"

namespace ovaldem::run {

struct PointStatus {
  enum class State { kPending, kRunning, kDone, kFailed };
  State state = State::kPending;
  bool partial = false;         // pending with work to resume (a killed run)
  std::string error;            // failed: the run's one-line error
  std::string where;            // running: "host pid" or the Slurm task
  double wall_s = 0.0;          // done: preparation + shear wall time
  double gamma = std::nan("");  // running: the shear strain reached (NaN: not shearing yet)
};
const char* state_name(PointStatus::State s);

// What the point's directory says.
PointStatus point_status(const std::filesystem::path& dir);

// Writes each point's case.toml (what its run reads: a point's directory
// is all a local or Slurm task needs). Throws std::runtime_error before
// writing anything when a point's directory holds a run of another case
// (the study was edited since).
void place_points(const Study& study, const std::filesystem::path& out);

struct Case;
// Where the points of a study in `out` keep the specimen of a case.
std::filesystem::path shared_specimen_dir(const std::filesystem::path& out, const Case& c);

// Runs the point in `dir` in this process (`ovaldem point DIR`), resuming
// whatever it left, with the markers kept: the executors' unit of work.
// Points whose cases prepare alike (case_file.hpp: preparation_key) share
// one specimen, in DIR/../specimens/<key>/: the first point to need it
// prepares it (holding a lock file there), the others wait and copy it
// (a density search of several preparations is done once per specimen,
// not once per point). Rethrows the run's error after writing it to
// error.txt.
void run_point(const std::filesystem::path& dir, int threads);

// The study, each point's parameters and state, and the count of points in
// each state: what out/manifest.json holds and `sweep --status --json` prints.
Json study_manifest(const Study& study, const std::filesystem::path& out);
// out/manifest.json.
void write_manifest(const Study& study, const std::filesystem::path& out);

// The values sweep.csv holds after a point's parameters and state, in
// their order, and how figures label them: the one list that the table,
// its markdown and `ovaldem plot sweep.csv` read. Per-cycle columns
// (cycleK_peak_tau_Pa, cycleK_min_tau_Pa, cycleK_sigma_v_end_Pa) stand
// where the entry "cycles" does.
struct SweepColumn {
  const char* key;    // the summary.json key (wall_s: the sum of the two wall times)
  const char* label;  // "quantity, variant [unit]" on a figure's axis
  bool in_markdown;   // shown in sweep.md's tables
};
const std::vector<SweepColumn>& sweep_columns();

// out/sweep.csv and out/sweep.md: a row per point, its parameters and
// its summary (run/run_case.cpp's summary.json). Returns how many are done.
int collect_sweep(const Study& study, const std::filesystem::path& out);
// What collect_sweep writes to sweep.csv, as text, writing nothing (the
// viewer's table and plots are read from this, as `ovaldem plot` reads the file).
std::string sweep_csv_text(const Study& study, const std::filesystem::path& out);

// `ovaldem sweep STUDY --compare KEY=A,B`: for every value column, the
// difference of the means over the seeds between the done points with KEY
// at A and at B, with its 95% confidence interval (Welch), as a table on
// stdout; once for each combination of the study's other axes (the seed
// aside). Throws std::runtime_error naming the study when KEY is no axis,
// a value is none of its values or no combination has done points at both.
void compare_sweep(const Study& study, const std::filesystem::path& out, const std::string& spec);

}  // namespace ovaldem::run
