// SPDX-License-Identifier: MIT
#pragma once
// The per-element sums of the pair forces of a step (PairForces), laid out
// to vectorise across elements: for a group of kSumGroup consecutive
// elements, round r holds every element's r-th pair in increasing pair
// order (a zero entry where it has fewer), so round by round each lane adds
// one pair to its own element. (Groups, not whole blocks: a group runs as
// many rounds as its own busiest element has pairs.) An element's sum thus takes its pairs in
// increasing order, the same additions on any thread and at any SIMD level
// (simd.hpp), and no branch depends on how many pairs it has (a scalar loop
// over a varying count mispredicts about once per element).
//
// It also records which pair blocks (kPairBlock) each element block reads,
// so that the step can run it as soon as they are done (world.cpp).

#include <cstdint>
#include <vector>

#include "solver/leapfrog.hpp"
#include "solver/neighbor_list.hpp"
#include "solver/pair_forces.hpp"
#include "solver/thread_pool.hpp"

namespace ovaldem::solver {

// The pair blocks [first, last] an element block's pairs lie in (none:
// last < first).
struct PairBlockRange {
  std::int32_t first = INT32_MAX, last = -1;
};

class PairSums {
 public:
  static constexpr std::size_t kSumGroup = 16;  // divides kElementBlock
  // Indexes the pairs of `elements` elements, on the pool's threads.
  void index(const ContactPairs& pairs, std::size_t elements, ThreadPool& pool);
  std::size_t blocks() const { return needs_.size(); }
  const PairBlockRange& needs(std::size_t block) const { return needs_[block]; }
  // The sums over the pairs of the n elements of block `block` into fx, fy
  // and torque [n] (f: this step's forces of the indexed pairs).
  void sum(std::size_t block, std::size_t n, const PairForces& f, double* fx, double* fy, double* torque) const;
  // Bytes held, and read per element by a step.
  std::size_t bytes() const;
  double slot_bytes_per_element() const;

 private:
  std::int32_t pairs_ = 0;
  std::vector<std::int32_t> slots_;        // per group, rounds x kSumGroup entries of PairForces::torque
  std::vector<std::int32_t> group_start_;  // offset of each group's rounds in slots_, and the end
  std::vector<PairBlockRange> needs_;
  std::vector<std::int32_t> count_;  // scratch of index()
};

}  // namespace ovaldem::solver
