// SPDX-License-Identifier: MIT
#pragma once
// What a World's step runs on (world.hpp, "Threads"): the pool, each
// thread's scratch, every block's result, the sums of the pairs' forces per
// element, and per thread its element blocks in the order they can run.
// The world holds one through StepScheduleHandle and world.hpp only names
// it: the pool, the sums and the kernels' scratch stay the solver's own
// headers, not the installed API.

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "solver/energy.hpp"
#include "solver/leapfrog.hpp"
#include "solver/pair_forces.hpp"
#include "solver/pair_sums.hpp"
#include "solver/thread_pool.hpp"

namespace ovaldem::solver {

// What a block of elements adds up, per plate (0 bottom, 1 top).
struct ElementBlockResult {
  double plate_fx[2] = {0, 0}, plate_fy[2] = {0, 0};  // contact forces on the plate lines
  int plate_contacts[2] = {0, 0};
  double layer_fx[2] = {0, 0}, layer_fy[2] = {0, 0};  // forces on the glued layers
  std::array<double, 4> stress{};                     // F (x) l of plate contacts with free elements
  double checksum = 0.0;                              // finite while the state is
  bool moved = false;                                 // an element went beyond half the skin
  std::int64_t runaway = -1;                          // first element whose plate contact's geometry no longer holds
  double runaway_overlap = 0.0, runaway_depth = 0.0;
  ContactLosses dissipated;  // by plate contacts [J]
  EnergyState energy;        // on request
  double depth_ratio = 0.0;  // of plate contacts, on request
};

struct ThreadScratch {
  PairScratch pairs;
  LeapfrogScratch elements;
  std::vector<std::int32_t> waiting;  // element blocks that wait for another thread's pairs
  // A block's velocities before the leapfrog, for the kinetic energy at
  // the step (energy.hpp), when asked.
  double vx[kElementBlock], vy[kElementBlock], omega[kElementBlock];
};

struct StepSchedule {
  // How many of its pair blocks a thread has done in this step.
  struct alignas(64) Progress {
    std::atomic<int> done{0};
    Progress() = default;
    Progress(const Progress&) {}  // (a copied world starts its own count)
    Progress& operator=(const Progress&) { return *this; }
  };

  // (A copy runs on a pool of its own with as many threads: ThreadPoolHandle.)
  explicit StepSchedule(int threads = 1) : pool(threads), scratch(static_cast<std::size_t>(threads)) {}
  int threads() const { return pool.threads(); }
  void set_threads(int threads);
  // Each thread's element blocks in the order their pairs get done: by the
  // last pair block they need.
  void plan();
  // Whether every pair block in `need` is done, whichever thread has it.
  bool pairs_done(const PairBlockRange& need) const;
  std::size_t bytes() const;

  ThreadPoolHandle pool;
  std::vector<ThreadScratch> scratch;  // one per thread
  std::vector<PairBlockResult> pair_blocks;
  std::vector<ElementBlockResult> element_blocks;
  // The sums of the pairs' forces per element, indexed anew after a rebuild.
  PairSums sums;
  bool sums_indexed = false;
  std::vector<std::vector<std::int32_t>> order;  // per thread: its element blocks, in plan()'s order
  std::vector<Progress> progress;
};

}  // namespace ovaldem::solver
