// SPDX-License-Identifier: MIT
#pragma once
// A small pool of worker threads for the phases of one time step (
// threads live inside the solver's step).
//
// Determinism by construction: callers split their work into blocks whose
// number and size never depend on the thread count, and each block writes
// its results to a place of its own (a per-pair or per-element slot, a
// per-block partial sum that is added up in block order afterwards). Which
// thread ran a block then cannot change a bit of the result, so a state is
// the same for 1, 2, 3 or 4 threads.
//
// Workers spin briefly between phases (a step at the paper's 1000 elements
// lasts tens of microseconds, far less than a sleep and wake-up), then sleep
// on a condition variable when the solver pauses for longer.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace ovaldem::solver {

// The CPUs this process may run on: its affinity mask (what taskset, a
// cgroup's cpuset and Slurm's task binding set), else the machine's cores.
int affinity_cpus();

class ThreadPool {
 public:
  // threads >= 1; 1 runs everything on the caller, with no worker at all.
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return threads_; }

  // Calls body(block, thread) for every block in [0, blocks), in increasing order
  // within each thread: thread t takes the contiguous range
  // [t * blocks / T, (t + 1) * blocks / T), so consecutive steps give each
  // thread the same part of memory. Returns when all are done; the first
  // exception of the lowest thread is rethrown here.
  template <class Body>
  void for_blocks(int blocks, Body&& body) {
    if (threads_ == 1 || blocks <= 1) {
      for (int b = 0; b < blocks; ++b) body(b, 0);
      return;
    }
    auto job = [&](int t) {
      const int begin = static_cast<int>(static_cast<long>(blocks) * t / threads_);
      const int end = static_cast<int>(static_cast<long>(blocks) * (t + 1) / threads_);
      for (int b = begin; b < end; ++b) body(b, t);
    };
    dispatch(&invoke<decltype(job)>, &job);
  }

 private:
  using Job = void (*)(void* context, int thread);
  template <class F>
  static void invoke(void* context, int thread) {
    (*static_cast<F*>(context))(thread);
  }
  void dispatch(Job job, void* context);
  void work(int thread);
  void run_guarded(int thread);

  int threads_;
  bool oversubscribed_;  // more threads than cores: do not spin
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  std::atomic<std::uint32_t> generation_{0};  // bumped per dispatch
  std::atomic<int> pending_{0};               // workers still running the current job
  std::atomic<bool> stop_{false};
  std::mutex sleep_;  // for those that wait longer than a spin
  std::condition_variable work_ready_, work_done_;
};

// A pool held as a value: a copy gets a pool of its own with as many
// threads (a copied World steps independently of its original).
class ThreadPoolHandle {
 public:
  explicit ThreadPoolHandle(int threads = 1) : pool_(std::make_unique<ThreadPool>(threads)) {}
  ThreadPoolHandle(const ThreadPoolHandle& other) : ThreadPoolHandle(other.threads()) {}
  ThreadPoolHandle& operator=(const ThreadPoolHandle& other) {
    if (this != &other) pool_ = std::make_unique<ThreadPool>(other.threads());
    return *this;
  }
  ThreadPoolHandle(ThreadPoolHandle&&) noexcept = default;
  ThreadPoolHandle& operator=(ThreadPoolHandle&&) noexcept = default;

  int threads() const { return pool_ ? pool_->threads() : 1; }
  ThreadPool& operator*() { return *pool_; }
  ThreadPool* operator->() { return pool_.get(); }

 private:
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace ovaldem::solver
