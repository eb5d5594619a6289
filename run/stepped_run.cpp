// SPDX-License-Identifier: MIT
// A case run a piece at a time (run/stepped_run.hpp).

#include "run/stepped_run.hpp"

#include <stdexcept>

#include "run/interrupt.hpp"
#include "run/run_directory.hpp"
#include "run/series_csv.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

SteppedRun::SteppedRun(Case c, const std::string& out_dir, Existing existing)
    : c_(std::move(c)), dir_(run_directory(c_, out_dir)) {
  claim_run_directory(dir_, c_.text, existing);
  if (existing == Existing::kResume) take_up();
}

void SteppedRun::take_up() {
  const ResumePoint at = resume_point(dir_);
  if (at.stage == RunStage::kComplete) {
    load((dir_ / "final.state").string());
    series_ = solver::read_text_file((dir_ / "series.csv").string());
    stage_ = RunStage::kComplete;
  } else if (at.stage == RunStage::kShearing) {
    load(at.state);
    const fs::path part = dir_ / "series.csv.part";
    series_ = read_series_prefix((fs::exists(part) ? part : dir_ / "series.csv").string(), world_->step_count(),
                                 world_->resists_rolling())
                  .text;
    stage_ = RunStage::kShearing;
  } else if (at.stage == RunStage::kPrepared) {
    load(at.state);
    stage_ = RunStage::kPrepared;
  }
}

SteppedRun::~SteppedRun() = default;

void SteppedRun::load(const std::string& state_path) {
  solver::SavedState s = solver::load_state(state_path);
  test_.reset();
  world_ = std::make_unique<solver::World>(std::move(s.world));
  if (s.shear) test_ = std::make_unique<solver::ShearTest>(*world_, std::move(*s.shear));
}

void SteppedRun::require(RunStage at_least, const char* what) const {
  if (stage_ == RunStage::kComplete)
    throw std::runtime_error(std::string(what) + ": the shear in " + dir_.string() + " is complete");
  if (stage_ < at_least) throw std::runtime_error(std::string(what) + ": prepare() the specimen first");
}

void SteppedRun::prepare(const RunWatcher& watcher) {
  if (stage_ != RunStage::kFresh)
    throw std::runtime_error("prepare(): " + dir_.string() + " already holds the specimen (specimen.state)");
  double seconds = 0.0;
  const solver::Specimen s = prepare_case(c_, seconds, watcher);
  save_specimen(dir_, s);
  write_wall_time(dir_, WallTime{seconds, 0.0, 0});
  world_ = std::make_unique<solver::World>(s.world);
  stage_ = RunStage::kPrepared;
}

long SteppedRun::step(long n) {
  require(RunStage::kPrepared, "step()");
  if (!test_) {
    world_->set_threads(case_threads(c_, false).threads);
    test_ = std::make_unique<solver::ShearTest>(*world_, c_.shear);
    series_ = series_header(world_->resists_rolling());
    stage_ = RunStage::kShearing;
  }
  const long every = c_.output.sample_every;
  long done = 0;
  for (; done < n && !test_->done(); ++done) {
    if (const int signal = stop_signal())
      throw Interrupted(signal_name(signal) + " at shear step " + std::to_string(test_->steps_done()) + " (gamma " +
                        std::to_string(test_->gamma()) + "): the run stands there, checkpoint() keeps it");
    const bool measure = test_->steps_done() % every == 0;
    test_->step(measure);
    if (measure) series_ += series_row(test_->sample(), world_->resists_rolling());
  }
  return done;
}

void SteppedRun::checkpoint() const {
  require(RunStage::kPrepared, "checkpoint()");
  if (!test_) return;  // specimen.state is the checkpoint of a prepared run
  solver::write_text_file((dir_ / "series.csv.part").string(), series_);
  solver::save_state((dir_ / "checkpoint.state").string(), *world_, test_.get());
}

CaseResult SteppedRun::shear(const RunWatcher& watcher) {
  require(RunStage::kPrepared, "shear()");
  checkpoint();
  CaseResult r;
  try {
    r = run_case_result(c_, dir_.string(), MovieRequest{}, watcher, Existing::kResume);
  } catch (const Interrupted&) {
    take_up();  // from the checkpoint the stop wrote
    throw;
  }
  take_up();
  return r;
}

}  // namespace ovaldem::run
