// SPDX-License-Identifier: MIT
// Snapshots of a shear to a sink (run/shear_output.hpp): what frames and
// exports have in common.

#include "run/shear_output.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::run {

SnapshotOutput::SnapshotOutput(const ShearRun& run, std::unique_ptr<solver::SnapshotSink> sink, long every)
    : run_(run), sink_(std::move(sink)), every_(every) {}

void SnapshotOutput::before_step(long k) {
  if (k % every_ == 0) sink_->consume(solver::make_snapshot(run_.world, &run_.test.state(), run_.c.name));
}

void SnapshotOutput::finish() {
  sink_->consume(solver::make_snapshot(run_.world, &run_.test.state(), run_.c.name));
  sink_->close();
}

}  // namespace ovaldem::run
