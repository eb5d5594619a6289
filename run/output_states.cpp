// SPDX-License-Identifier: MIT
// States and checkpoints of a shear (run/shear_output.hpp): a snapshot
// every output.state_every_strain of strain path, and checkpoint.state
// every output.checkpoint_minutes of wall time. Both can be resumed from.

#include <cstdio>

#include "run/shear_output.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

namespace {

class StatesOutput : public ShearOutput {
 public:
  StatesOutput(const ShearRun& run, ResumableSaver& saver) : run_(run), saver_(saver) {
    make_directory(run.dir / "states");
    // The snapshots the uninterrupted run had written by this state.
    if (run.k_start > 0)
      while (run.test.state().path >= next_) {
        ++index_;
        next_ += every();
      }
  }

  void after_step(long, bool) override {
    if (run_.test.state().path < next_) return;
    char name[32];
    std::snprintf(name, sizeof name, "state_%05d.bin", index_++);
    saver_.save(run_.dir / "states" / name);
    next_ += every();
  }

 private:
  double every() const { return run_.c.output.state_every_strain; }

  const ShearRun& run_;
  ResumableSaver& saver_;
  double next_ = 0.0;
  int index_ = 0;
};

class CheckpointsOutput : public ShearOutput {
 public:
  CheckpointsOutput(const ShearRun& run, ResumableSaver& saver)
      : run_(run), saver_(saver), every_s_(60.0 * run.c.output.checkpoint_minutes) {}

  void after_step(long k, bool) override {
    if (k % 256 != 0 || saver_.seconds() - last_s_ < every_s_) return;
    saver_.save(run_.dir / "checkpoint.state");
    last_s_ = saver_.seconds();
  }

 private:
  const ShearRun& run_;
  ResumableSaver& saver_;
  double every_s_, last_s_ = 0.0;
};

}  // namespace

std::unique_ptr<ShearOutput> states_output(const ShearRun& run, ResumableSaver& saver) {
  if (!(run.c.output.state_every_strain > 0.0)) return nullptr;
  return std::make_unique<StatesOutput>(run, saver);
}

std::unique_ptr<ShearOutput> checkpoints_output(const ShearRun& run, ResumableSaver& saver) {
  return std::make_unique<CheckpointsOutput>(run, saver);
}

}  // namespace ovaldem::run
