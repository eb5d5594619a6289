// SPDX-License-Identifier: MIT
#pragma once
// Broad phase: a cell list over the auxiliary (bounding) circles, periodic in
// x, feeding a Verlet list of candidate pairs that is reused across steps
// until some particle has moved more than half the skin (paper section 2:
// "first, the judgement of contacts between the two auxiliary circles").
//
// For ovals the list is tighter than the auxiliary circles: a pair whose
// gap along the line of centres (a lower bound of the distance of the two
// ellipses) exceeds what the two can close before the next rebuild is left
// out. Until then each element moves less than skin/2 and turns less than
// turn_limit, and turning by an angle t moves the support line of an
// ellipse with semi-axes a >= b by at most (a^2 - b^2)/(2b) t (its turn
// reach times t; zero for a disk), so a pair is kept when
//   gap < skin + (turn reach_i + turn reach_j) turn_limit.
//
// The pairs also carry each contact's history (tangential spring and the
// last common normal), so the hot loop reads contiguous arrays and does no
// lookups. History survives a rebuild by matching stable particle ids in one
// place: NeighborList::rebuild.
//
// Pairs are stored as a structure of arrays in the order of the element that
// found them, so that a block of pairs touches a compact range of elements:
// the forces of a step are computed per pair into buffers and summed per
// element in increasing pair order (pair_sums.hpp), whatever the thread
// count. Within each block of kPairBlock pairs (the unit of the force pass)
// the pairs that were touching at the build come first, each part in that
// order: the force pass runs its narrow phase and the contact law in full
// over a block's head only (pair_forces.cpp).

#include <cstdint>
#include <vector>

#include "solver/collide.hpp"
#include "solver/particles.hpp"

namespace ovaldem::solver {

class ThreadPool;  // thread_pool.hpp: the rebuild's pair search runs on it

// Pairs per block of the force pass: a block's scratch (12 kB) stays in L1.
constexpr std::size_t kPairBlock = 128;

struct ContactPairs {
  std::vector<std::int32_t> i, j;  // particle slots; j's image near i is at x[j] + wrap width
  std::vector<std::int8_t> wrap;   // periodic image of j, in cell widths: -1, 0 or 1
  std::vector<double> spring;      // tangential spring elongation [m] (contact_law.hpp), 0 where not touching
  // Last common normal i -> j and friends (ellipses: ContactWarmStart),
  // field by field: next to the index arrays, a loop over them vectorises.
  // Kept only where some element is an oval (disks need no search).
  bool keeps_warm = true;
  std::vector<double> warm_nx, warm_ny, warm_inv_sa, warm_inv_sb, warm_inv_g2;
  std::vector<std::uint8_t> touching;  // 1: in geometric contact at the last force evaluation
  // The rolling spring's displacement [m] (rolling_law.hpp), 0 where not
  // touching; kept only where the law resists rolling (else empty).
  bool keeps_rolling = false;
  std::vector<double> rolling;

  std::size_t size() const { return i.size(); }
  std::size_t bytes() const;  // held (capacity)
  // (Without kept warm starts: the line of centres along x.)
  ContactWarmStart warm(std::size_t k) const {
    if (!keeps_warm) return {1.0, 0.0};
    return {warm_nx[k], warm_ny[k], warm_inv_sa[k], warm_inv_sb[k], warm_inv_g2[k]};
  }
  void set_warm(std::size_t k, const ContactWarmStart& w) {
    warm_nx[k] = w.nx;
    warm_ny[k] = w.ny;
    warm_inv_sa[k] = w.inv_sa;
    warm_inv_sb[k] = w.inv_sb;
    warm_inv_g2[k] = w.inv_g2;
  }
  // Calls f(&ContactPairs::array) for every per-pair array: the one list
  // that clear, append, the reordering and bytes() go through (the warm
  // starts and the rolling springs are empty where none are kept).
  template <class F>
  static void for_each_array(F&& f) {
    f(&ContactPairs::i), f(&ContactPairs::j), f(&ContactPairs::wrap), f(&ContactPairs::spring);
    f(&ContactPairs::warm_nx), f(&ContactPairs::warm_ny), f(&ContactPairs::warm_inv_sa);
    f(&ContactPairs::warm_inv_sb), f(&ContactPairs::warm_inv_g2), f(&ContactPairs::touching);
    f(&ContactPairs::rolling);
  }
  void clear();
  void append(const ContactPairs& more);
  // Within each block of kPairBlock pairs, the touching pairs first (each
  // part in its old order), the blocks on the pool's threads.
  void put_touching_first(ThreadPool& pool);
  void push(std::int32_t a, std::int32_t b, std::int8_t wrap, double spring, const ContactWarmStart& warm,
            bool touching, double rolling = 0.0);
};

class NeighborList {
 public:
  // skin: extra distance [m] beyond touching auxiliary circles kept in the
  // list. width: periodic cell width [m].
  NeighborList(double skin, double width);

  // True when a particle has moved more than skin/2, or an oval turned more
  // than turn_limit, since the last rebuild, or when the list has never
  // been built.
  bool stale(const Particles& p) const;

  // Wraps positions into [0, width), rebuilds the candidate pairs and carries
  // over the history of pairs that were touching. With `order`, the
  // particles are first put into the order of their cells along a Morton
  // curve (spatial_order.hpp), so that neighbours in space are neighbours in
  // memory, and *order receives the permutation (new slot s holds what was
  // in slot (*order)[s]) for the caller's own per-slot arrays. The search
  // for pairs runs on the pool's threads, each over a contiguous range of
  // elements, and their lists are joined in element order: the same list
  // for any thread count.
  void rebuild(Particles& p, ThreadPool& pool, std::vector<std::int32_t>* order = nullptr);

  ContactPairs& pairs() { return pairs_; }
  const ContactPairs& pairs() const { return pairs_; }
  // Whether the pairs keep a rolling spring (the law resists rolling):
  // turned on, every pair's starts unloaded; off, they are dropped.
  void keep_rolling(bool on);
  // For a list read from a version-1 state file, which kept no angles: the
  // current angles stand for those of the build. (Such a list holds every
  // pair within the auxiliary circles, so none was left out by turn_limit.)
  void assume_built_angles(const Particles& p);

  // Positions and angles at the last build (what stale compares with), in
  // single precision: they only decide when to rebuild, and the limits
  // below are tightened by their rounding.
  const float* built_x() const { return x_built_.data(); }
  const float* built_y() const { return y_built_.data(); }
  const float* built_theta() const { return theta_built_.data(); }
  // The largest turn [rad] of an oval before the list is stale (infinite
  // when every element is a disk).
  double turn_limit() const { return turn_limit_; }
  // What stale compares with the built pose as stored: skin/2 and
  // turn_limit less the largest rounding of a stored position or angle, so
  // that no element has moved more than skin/2 or turned more than
  // turn_limit from its true built pose while the list is kept.
  double moved_check() const { return moved_check_; }
  double turn_check() const { return turn_check_; }
  double skin() const { return skin_; }
  double width() const { return width_; }
  long rebuild_count() const { return rebuilds_; }
  // Bytes held by the list (for the memory report of the benchmarks).
  std::size_t bytes() const;

 private:
  friend class StateCodec;  // state_io.cpp
  double skin_, width_;
  long rebuilds_ = 0;
  // The list, and each thread's part of it while the search runs
  // (find_pairs), on cache lines of their own: a push moves a vector's end,
  // and a line it shares with what the other threads read at every
  // candidate (skin_, width_, turn_limit_, the cells and the history)
  // costs them a miss each time. When thread 0's pushes shared a line with
  // skin_ and width_, two threads searched only 1.2x faster than one at
  // 10^5 elements, 1.8x without (docs/PERFORMANCE.md).
  alignas(64) ContactPairs pairs_;
  alignas(64) std::vector<float> x_built_, y_built_, theta_built_;
  double turn_limit_ = 0.0;
  double moved_check_ = 0.0, turn_check_ = 0.0;
  void set_checks();  // from skin_, turn_limit_ and the stored pose
  // Scratch reused across rebuilds.
  std::vector<std::int32_t> cell_of_, cell_start_, cell_items_;
  // The pairs that were touching at the last force evaluation, by the lower
  // of their two stable ids: those of id `lo` are history_[history_start_[lo]]
  // up to history_[history_start_[lo + 1]] (a counting sort, so a lookup
  // reads one short run where a binary search over all of them missed the
  // cache at its deeper levels; with two threads that search slowed the
  // pair search by 1.5x at 10^5 elements: docs/PERFORMANCE.md).
  struct History {
    std::int32_t partner;  // the higher id
    std::int32_t pair;     // its warm start in history_warm_ and rolling spring in history_rolling_, when kept
    double spring;
  };
  std::vector<History> history_;
  std::vector<std::int32_t> history_start_;
  std::vector<ContactWarmStart> history_warm_;  // by History::pair, when kept
  std::vector<double> history_rolling_;         // by History::pair, when kept
  // The binning grid of a rebuild: cells at least an interaction range wide.
  struct CellGrid {
    int ncx, ncy;
    double cell_w, y_min, range;
  };
  // The phases of rebuild().
  void keep_touching_history(const Particles& p);
  void bin_elements(const Particles& p, const CellGrid& g);
  void find_pairs(const Particles& p, const CellGrid& g, ThreadPool& pool);
  void find_pairs_of(const Particles& p, const CellGrid& g, std::size_t begin, std::size_t end,
                     ContactPairs& out) const;
  void consider(const Particles& p, std::int32_t a, std::int32_t b, ContactPairs& out) const;
  struct alignas(64) Found {
    ContactPairs pairs;
  };
  std::vector<Found> found_;  // the pairs found by threads 1, 2, ... (thread 0's go to pairs_)
};

}  // namespace ovaldem::solver
