// SPDX-License-Identifier: MIT
// Someone watching the shear (run/shear_output.hpp; the viewer): called
// every watcher.shear_every steps and once after the last.

#include "run/shear_output.hpp"

namespace ovaldem::run {

namespace {

class WatcherOutput : public ShearOutput {
 public:
  explicit WatcherOutput(const ShearRun& run) : run_(run) {}
  void before_step(long k) override {
    if (k % run_.watcher.shear_every == 0) run_.watcher.shear(run_.world, run_.test);
  }
  void finish() override { run_.watcher.shear(run_.world, run_.test); }

 private:
  const ShearRun& run_;
};

}  // namespace

std::unique_ptr<ShearOutput> watcher_output(const ShearRun& run) {
  if (!run.watcher.shear) return nullptr;
  return std::make_unique<WatcherOutput>(run);
}

}  // namespace ovaldem::run
