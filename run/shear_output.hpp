// SPDX-License-Identifier: MIT
#pragma once
// The outputs of a shear, each a sink the shear loop (run/run_case.cpp)
// calls around every step: frames, exports, the watcher, the series,
// states and checkpoints. Adding an output is adding a file that makes one
// (run/output_*.cpp) and a line in make_shear_outputs.
//
// Cadences count steps of shear (ShearTest::steps_done), so a resumed shear
// writes what the uninterrupted one would have from its state on.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "run/case_file.hpp"
#include "run/run_case.hpp"
#include "run/run_directory.hpp"
#include "run/series_csv.hpp"
#include "solver/shear_test.hpp"
#include "solver/snapshot_sink.hpp"
#include "solver/world.hpp"

namespace ovaldem::run {

// What every output sees: the run and where it writes.
struct ShearRun {
  const Case& c;
  solver::World& world;
  solver::ShearTest& test;
  std::filesystem::path dir;
  const MovieRequest& movie;
  const RunWatcher& watcher;
  long k_start = 0;  // the shear step the run starts (or resumes) at
};

class ShearOutput {
 public:
  virtual ~ShearOutput() = default;
  // Before shear step k, on the state it starts from.
  virtual void before_step(long /*k*/) {}
  // After the step that made the count k; `measured`: it took a sample.
  virtual void after_step(long /*k*/, bool /*measured*/) {}
  // After the last step (the final state), before the files are committed.
  virtual void finish() {}
};

// The series: samples in memory and series.csv.part on disk, committed as
// series.csv at the end.
class SeriesOutput : public ShearOutput {
 public:
  SeriesOutput(const ShearRun& run, SeriesPrefix before);
  void after_step(long k, bool measured) override;
  // The rows so far on disk (before a state is saved that a resume reads).
  void flush();
  // Renames series.csv.part to series.csv.
  void commit();
  const std::vector<solver::ShearSample>& samples() const { return samples_; }

 private:
  const ShearRun& run_;
  std::vector<solver::ShearSample> samples_;
  std::filesystem::path temp_;
  std::ofstream csv_;
};

// States a run can resume from: the series they need goes to disk first,
// then the state, then the wall time spent so far.
class ResumableSaver {
 public:
  ResumableSaver(const ShearRun& run, SeriesOutput& series, WallTime& wall, double shear_before);
  void save(const std::filesystem::path& path);
  double seconds() const;  // this segment's wall time so far

 private:
  const ShearRun& run_;
  SeriesOutput& series_;
  WallTime& wall_;
  double shear_before_;
  std::chrono::steady_clock::time_point start_;
};

// Snapshots of the state before every `every`-th step, and of the last, to
// a sink (frames, exports), which it closes at the end.
class SnapshotOutput : public ShearOutput {
 public:
  SnapshotOutput(const ShearRun& run, std::unique_ptr<solver::SnapshotSink> sink, long every);
  void before_step(long k) override;
  void finish() override;

 private:
  const ShearRun& run_;
  std::unique_ptr<solver::SnapshotSink> sink_;
  long every_;
};

// Each output's maker (its own file), nullptr where the run asks for none.
std::unique_ptr<ShearOutput> frames_output(const ShearRun& run);                              // run/output_frames.cpp
std::unique_ptr<ShearOutput> exports_output(const ShearRun& run);                             // run/output_exports.cpp
std::unique_ptr<ShearOutput> watcher_output(const ShearRun& run);                             // run/output_watcher.cpp
std::unique_ptr<ShearOutput> states_output(const ShearRun& run, ResumableSaver& saver);       // run/output_states.cpp
std::unique_ptr<ShearOutput> checkpoints_output(const ShearRun& run, ResumableSaver& saver);  // run/output_states.cpp

}  // namespace ovaldem::run
