// SPDX-License-Identifier: MIT
#pragma once
// A run's output directory, and how far the run in it got: what `ovaldem run
// --resume` (and the sweep's executors) continue from.
//
//   case.toml          the case as it was run (a resumed run must match it)
//   specimen.state     the prepared specimen (once preparation is done)
//   density.json       with a density target: e_min, e_max, the trials
//   preparation.json   where the preparation's steps went, by stage
//   states/*.bin       snapshots every output.state_every_strain of shear
//   checkpoint.state   the newest checkpoint: every output.checkpoint_minutes
//                      of wall time, and when a stop signal arrives
//   series.csv.part    the series as it grows (flushed before every state)
//   wall_time.json     wall seconds spent so far, over all segments
//   series.csv, final.state, summary.json: the complete run (summary last)
//
// Every file is written under a temporary name and renamed when complete,
// so whatever has its final name is whole.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/specimen.hpp"

namespace ovaldem::run {

struct WallTime {
  double prepare_s = 0.0, shear_s = 0.0;
  int segments = 0;  // runs of the process that worked on it
};
// Zeros when the file is absent.
WallTime read_wall_time(const std::filesystem::path& dir);
void write_wall_time(const std::filesystem::path& dir, const WallTime& wall);

// density.json: what the density search did (absent: no target).
void write_density_search(const std::filesystem::path& dir, const solver::DensitySearch& search);
std::optional<solver::DensitySearch> read_density_search(const std::filesystem::path& dir);

// preparation.json: the preparation's stages (empty when absent: a run
// prepared before the file existed).
void write_preparation_stages(const std::filesystem::path& dir, const std::vector<solver::PreparationStage>& stages);
std::vector<solver::PreparationStage> read_preparation_stages(const std::filesystem::path& dir);

// A prepared specimen into `dir`: density.json, preparation.json, and last
// specimen.state (whose presence says the preparation is done).
void save_specimen(const std::filesystem::path& dir, const solver::Specimen& specimen);

// How far a run has come: the stages of a run directory, which a resume
// goes on from and a SteppedRun walks through.
enum class RunStage { kFresh, kPrepared, kShearing, kComplete };

struct ResumePoint {
  RunStage stage = RunStage::kFresh;
  std::string state;  // Prepared: specimen.state; Shearing: the newest state of the shear
};
// Where a run in `dir` stands. A state that cannot be read is passed over
// for the next newest, with a note on stderr.
ResumePoint resume_point(const std::filesystem::path& dir);

// Creates `dir` (and its parents); throws std::runtime_error "cannot create
// output directory DIR: REASON".
void make_directory(const std::filesystem::path& dir);

// What a run does with a directory that already holds a run's outputs.
enum class Existing {
  kRefuse,     // stops with RunDirectoryTaken: the default, so that no run is lost
  kResume,     // goes on from where that run stands (a run of the same case only)
  kOverwrite,  // removes them once this run starts (its case read and its outputs checked)
};

// A fresh run's refusal of a directory that holds a run: `held` says what
// ("a complete run", "a run interrupted at gamma 0.1234", ...). Each face
// says its own two ways on (--resume and --overwrite on the command line).
struct RunDirectoryTaken : std::runtime_error {
  RunDirectoryTaken(const std::filesystem::path& dir, const std::string& held);
  std::filesystem::path dir;
  std::string held;
};

// What `dir` holds of a run, in words: "a complete run (summary.json)", "a
// run interrupted at gamma G (FILE)", "a prepared specimen (specimen.state)",
// "a run's outputs (FILE)"; "" when it holds none (case.toml alone is none).
std::string run_held(const std::filesystem::path& dir);

// Makes `dir` this case's: creates it and writes case.toml. A directory that
// holds a run's outputs is refused (Refuse: RunDirectoryTaken), taken up
// (Resume: std::runtime_error naming the directory when its case.toml is
// another case's) or emptied of them (Overwrite), so that nothing of an
// earlier run is later taken for this one's. Returns what it held ("": none,
// and always "" for Resume, which finds that out itself).
std::string claim_run_directory(const std::filesystem::path& dir, const std::string& case_text, Existing existing);

}  // namespace ovaldem::run
