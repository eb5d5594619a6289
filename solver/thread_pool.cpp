// SPDX-License-Identifier: MIT
#include "solver/thread_pool.hpp"

#include <algorithm>
#include <stdexcept>

#include <sched.h>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ovaldem::solver {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// About 100 us of pauses on this machine's cores: longer than the gap
// between two phases of a step, shorter than anything a user would notice.
constexpr int kSpins = 4000;

// Spins until done() (unless `spin` is false), then sleeps on `cv` until it is.
template <class Done>
void wait_until(bool spin, std::mutex& m, std::condition_variable& cv, Done done) {
  for (int s = 0; spin && s < kSpins; ++s) {
    if (done()) return;
    cpu_relax();
  }
  std::unique_lock<std::mutex> lock(m);
  cv.wait(lock, done);
}

}  // namespace

int affinity_cpus() {
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof mask, &mask) == 0) return std::max(1, CPU_COUNT(&mask));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1");
  oversubscribed_ = threads > affinity_cpus();
  errors_.resize(static_cast<std::size_t>(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(sleep_);
    stop_.store(true, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  work_ready_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::run_guarded(int thread) {
  try {
    job_(context_, thread);
  } catch (...) {
    errors_[static_cast<std::size_t>(thread)] = std::current_exception();
  }
}

void ThreadPool::dispatch(Job job, void* context) {
  job_ = job;
  context_ = context;
  pending_.store(threads_ - 1, std::memory_order_relaxed);
  {
    // Under the lock, so that a worker about to sleep either sees the new
    // generation or is already waiting when it is announced.
    std::lock_guard<std::mutex> lock(sleep_);
    generation_.fetch_add(1, std::memory_order_release);  // publishes job_ and context_
  }
  work_ready_.notify_all();
  run_guarded(0);
  wait_until(!oversubscribed_, sleep_, work_done_, [this] { return pending_.load(std::memory_order_acquire) == 0; });
  for (std::exception_ptr& e : errors_)
    if (e) {
      std::exception_ptr first = e;
      for (std::exception_ptr& other : errors_) other = nullptr;
      std::rethrow_exception(first);
    }
}

void ThreadPool::work(int thread) {
  // The generation the pool was made with, not the one this thread first
  // sees: a dispatch may come before the thread has started.
  std::uint32_t seen = 0;
  for (;;) {
    wait_until(!oversubscribed_, sleep_, work_ready_,
               [&] { return generation_.load(std::memory_order_acquire) != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    run_guarded(thread);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(sleep_);  // the dispatcher may be about to sleep
      work_done_.notify_one();
    }
  }
}

}  // namespace ovaldem::solver
