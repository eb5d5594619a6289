// SPDX-License-Identifier: MIT
#include "solver/step_schedule.hpp"

#include <algorithm>
#include <stdexcept>

#include "solver/world.hpp"

namespace ovaldem::solver {

void StepSchedule::set_threads(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1");
  if (threads == pool.threads()) return;
  pool = ThreadPoolHandle(threads);
  scratch.resize(static_cast<std::size_t>(threads));
}

void StepSchedule::plan() {
  const int n = threads();
  const auto blocks = static_cast<long>(sums.blocks());
  order.assign(static_cast<std::size_t>(n), {});
  for (int t = 0; t < n; ++t) {
    std::vector<std::int32_t>& mine = order[static_cast<std::size_t>(t)];
    for (long b = blocks * t / n; b < blocks * (t + 1) / n; ++b) mine.push_back(static_cast<std::int32_t>(b));
    std::stable_sort(mine.begin(), mine.end(), [this](std::int32_t a, std::int32_t b) {
      return sums.needs(static_cast<std::size_t>(a)).last < sums.needs(static_cast<std::size_t>(b)).last;
    });
  }
  progress.resize(static_cast<std::size_t>(n));
}

bool StepSchedule::pairs_done(const PairBlockRange& need) const {
  const int n = threads();
  const long blocks = static_cast<long>(pair_blocks.size());
  for (int u = 0; u < n; ++u) {
    const auto begin = static_cast<std::int32_t>(blocks * u / n);
    const auto end = static_cast<std::int32_t>(blocks * (u + 1) / n);
    if (need.last < begin || need.first >= end) continue;
    if (progress[static_cast<std::size_t>(u)].done.load(std::memory_order_acquire) <
        std::min(end, need.last + 1) - begin)
      return false;
  }
  return true;
}

std::size_t StepSchedule::bytes() const {
  return sums.bytes() + scratch.capacity() * sizeof(ThreadScratch) + pair_blocks.capacity() * sizeof(PairBlockResult) +
         element_blocks.capacity() * sizeof(ElementBlockResult);
}

StepScheduleHandle::StepScheduleHandle() : p_(std::make_unique<StepSchedule>()) {}
StepScheduleHandle::StepScheduleHandle(const StepScheduleHandle& other)
    : p_(std::make_unique<StepSchedule>(*other.p_)) {}
StepScheduleHandle& StepScheduleHandle::operator=(const StepScheduleHandle& other) {
  if (this != &other) p_ = std::make_unique<StepSchedule>(*other.p_);
  return *this;
}
StepScheduleHandle::StepScheduleHandle(StepScheduleHandle&&) noexcept = default;
StepScheduleHandle& StepScheduleHandle::operator=(StepScheduleHandle&&) noexcept = default;
StepScheduleHandle::~StepScheduleHandle() = default;

}  // namespace ovaldem::solver
