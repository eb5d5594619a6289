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

// The study, each point's parameters and state, and the count of points in
// each state: what out/manifest.json holds and `sweep --status --json` prints.
Json study_manifest(const Study& study, const std::filesystem::path& out);
// out/manifest.json.
void write_manifest(const Study& study, const std::filesystem::path& out);

// The markers' parts, for run_point (run/shared_specimen.hpp), which writes them.
// The first line of a marker file ("" when absent).
std::string first_line(const std::filesystem::path& path);
// This machine's name, as the running marker names it.
std::string host_name();

}  // namespace ovaldem::run
