// SPDX-License-Identifier: MIT
#pragma once
// Snapshots into export files as a run goes (run/shear --export DIR), the
// same sink as movies take: nothing is simulated twice. Each state is named
// by its step (step_000012345), and DIR/index.csv lists those written
// (stem, step, time, gamma), rewritten after each; a resumed run keeps the
// rows before its resume point and goes on. The collections (.pvd) are
// written at close.

#include <filesystem>
#include <vector>

#include "export/formats.hpp"
#include "solver/snapshot_sink.hpp"

namespace ovaldem::exports {

class ExportSink : public solver::SnapshotSink {
 public:
  // resume_step >= 0: keep the states of the index before that step.
  ExportSink(std::filesystem::path dir, const ExportFormat& format, long resume_step = -1);
  void consume(const solver::Snapshot& s) override;
  void close() override;

 private:
  std::filesystem::path dir_;
  const ExportFormat& format_;
  std::vector<SeriesEntry> series_;
};

}  // namespace ovaldem::exports
