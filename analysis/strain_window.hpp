// SPDX-License-Identifier: MIT
#pragma once
// Incremental fields: the displacement and rotation over the last strain
// window instead of since the start of shear. What the accumulated field
// mixes (the band the specimen had at gamma 5% with the one it has at 30%),
// the increment separates: it shows where the specimen shears *now*, the
// active band. A window ending at a snapshot starts at the latest earlier
// one at least `window` strain before it (1% slack: states and frames are
// saved at the first step past their strain, not exactly at it), or at the
// earliest one kept while the shear is younger than a window or has just
// turned back (a cyclic shear's reversal): a shorter window, whose start
// the snapshot's StrainWindow names.

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solver/snapshot.hpp"
#include "solver/snapshot_sink.hpp"

namespace ovaldem::analysis {

// What a window needs of its start: where every element was.
struct WindowStart {
  std::string name;  // the state's file name, or "step N" for a live run's
  long step = 0;
  double gamma = 0.0, top_x = 0.0;
  std::vector<double> ux, uy, rotation;
};
WindowStart window_start(const solver::Snapshot& s, std::string name);

// The index in `earlier_gammas` (earlier snapshots' strains, oldest first)
// a window of `window` strain ending at `gamma` starts from; none when
// there is no earlier snapshot.
std::optional<std::size_t> choose_window_start(const std::vector<double>& earlier_gammas, double gamma, double window);

// `now` (named `now_name`) with ux, uy and rotation counted from `start`,
// and its window set. Throws std::invalid_argument when the two are not of
// one shear (their element counts differ, or `now` has no reference).
solver::Snapshot incremental(const solver::Snapshot& now, const WindowStart& start, double window,
                             const std::string& now_name);

// The window starts a stream of snapshots keeps (a movie, a live run, the
// viewer): each one consumed becomes a start for later ones, and those a
// window has left behind are dropped.
class WindowHistory {
 public:
  explicit WindowHistory(double window);
  // The incremental snapshot of `s`, then `s` is kept as a start under `name`.
  solver::Snapshot next(const solver::Snapshot& s, const std::string& name);
  double window() const { return window_; }

 private:
  double window_;
  std::deque<WindowStart> starts_;
};

// A sink that passes each snapshot on as its incremental snapshot.
class WindowedSink : public solver::SnapshotSink {
 public:
  WindowedSink(std::unique_ptr<solver::SnapshotSink> inner, double window);
  void consume(const solver::Snapshot& snapshot) override;
  void close() override { inner_->close(); }

 private:
  std::unique_ptr<solver::SnapshotSink> inner_;
  WindowHistory history_;
};

}  // namespace ovaldem::analysis
