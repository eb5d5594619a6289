// SPDX-License-Identifier: MIT
#pragma once
// Where snapshots go: the solver knows only this interface (docs/ARCHITECTURE.md
// "Layout"). AsyncSink runs another sink on its own thread behind a
// bounded queue, so rendering and encoding overlap with stepping: when the
// queue is full the solver waits (memory stays bounded), and no snapshot is
// ever dropped.

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "solver/snapshot.hpp"

namespace ovaldem::solver {

class SnapshotSink {
 public:
  virtual ~SnapshotSink() = default;
  virtual void consume(const Snapshot& snapshot) = 0;
  // Called once after the last snapshot (finish files).
  virtual void close() {}
};

class AsyncSink : public SnapshotSink {
 public:
  AsyncSink(std::unique_ptr<SnapshotSink> inner, std::size_t capacity);
  // Without close() (an error or a stop signal unwinding the run) the
  // queued snapshots are dropped and the inner sink is destroyed unclosed:
  // an unfinished movie stays under its .part name. Never throws.
  ~AsyncSink() override;

  // Blocks while the queue is full. Rethrows an error of the worker.
  void consume(const Snapshot& snapshot) override;
  // Waits for the queue to drain, closes the inner sink, rethrows its error.
  void close() override;

 private:
  void work();
  void rethrow_locked();

  std::unique_ptr<SnapshotSink> inner_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Snapshot> queue_;
  bool closing_ = false, closed_ = false, abandoned_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace ovaldem::solver
