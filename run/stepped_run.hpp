// SPDX-License-Identifier: MIT
#pragma once
// A case run by its caller a piece at a time (the Python module's
// Simulation): prepared, stepped through its shear N steps at a time, and
// sheared to its end. Restartable by construction: it lives in a run
// directory (run/run_directory.hpp) as `ovaldem run` does, a checkpoint
// leaves there what `ovaldem run --resume` goes on from, and the end of the
// shear is that resume, so the files it writes are those of `ovaldem run`
// of the same case, byte for byte.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "run/case_file.hpp"
#include "run/run_case.hpp"
#include "run/run_directory.hpp"
#include "solver/shear_test.hpp"
#include "solver/world.hpp"

namespace ovaldem::run {

class SteppedRun {
 public:
  // Claims `out_dir` (default out/<case name>) for the case. A directory
  // that holds a run is refused (RunDirectoryTaken), unless `existing` is
  // Overwrite (its outputs removed) or Resume (taken up where a run of the
  // same case left it: its specimen, newest state, or end).
  SteppedRun(Case c, const std::string& out_dir, Existing existing);
  ~SteppedRun();

  // The specimen, written to specimen.state (and density.json, wall_time.json).
  void prepare(const RunWatcher& watcher = {});
  // `n` steps of the shear (its first call glues the plates), sampling the
  // series where `ovaldem run` does; writes nothing. Fewer when the shear
  // ends first. Throws Interrupted, between two steps, on a stop signal.
  long step(long n);
  // The state and the series so far as `ovaldem run --resume` reads them:
  // checkpoint.state and series.csv.part.
  void checkpoint() const;
  // The rest of the shear with every output of `ovaldem run` (a
  // checkpoint first when it was stepped).
  CaseResult shear(const RunWatcher& watcher = {});

  RunStage stage() const { return stage_; }
  const Case& case_() const { return c_; }
  const std::filesystem::path& directory() const { return dir_; }
  // The specimen or the shear's world; nullptr while fresh.
  const solver::World* world() const { return world_.get(); }
  // The shear, once stepped (or taken up or finished).
  const solver::ShearTest* test() const { return test_.get(); }
  // series.csv as far as the shear has been stepped (header and rows).
  const std::string& series_text() const { return series_; }

 private:
  // Where the run in the directory stands (run/run_directory.hpp's resume point).
  void take_up();
  void load(const std::string& state_path);
  void require(RunStage at_least, const char* what) const;

  Case c_;
  std::filesystem::path dir_;
  RunStage stage_ = RunStage::kFresh;
  std::unique_ptr<solver::World> world_;
  std::unique_ptr<solver::ShearTest> test_;
  std::string series_;
};

}  // namespace ovaldem::run
