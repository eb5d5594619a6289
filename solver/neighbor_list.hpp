#pragma once
// Broad phase: a cell list over the auxiliary (bounding) circles, periodic in
// x, feeding a Verlet list of candidate pairs that is reused across steps
// until some particle has moved more than half the skin (paper section 2:
// "first, the judgement of contacts between the two auxiliary circles").
//
// The pairs also carry each contact's history (tangential spring and the
// last common normal), so the hot loop reads contiguous arrays and does no
// lookups. History survives a rebuild by matching stable particle ids in one
// place: NeighborList::rebuild (STYLE.md habit 3).
//
// Pairs are stored as a structure of arrays in the order of the element that
// found them, so that a block of pairs touches a compact range of elements,
// and every element has the list of its pairs in increasing order
// (element_pairs): the forces of a step are computed per pair into buffers
// and summed per element in that fixed order, whatever the thread count.

#include <cstdint>
#include <vector>

#include "solver/collide.hpp"
#include "solver/particles.hpp"

namespace ovaldem {

struct ContactPairs {
  std::vector<std::int32_t> i, j;        // particle slots; j's image near i is at x[j] + shift
  std::vector<double> shift;             // periodic image offset of j [m]: 0 or +-width
  std::vector<double> spring;            // tangential spring elongation [m] (contact_law.hpp)
  std::vector<ContactWarmStart> warm;    // last common normal i -> j and friends (ellipses)
  std::vector<std::int32_t> touching;    // 1: in geometric contact at the last force evaluation
                                         // (32 bits, as wide as the indices: the law's loop vectorises)

  std::size_t size() const { return i.size(); }
  void clear();
  void push(std::int32_t a, std::int32_t b, double shift, double spring,
            const ContactWarmStart& warm, bool touching);
};

class NeighborList {
 public:
  // skin: extra distance [m] beyond touching auxiliary circles kept in the
  // list. width: periodic cell width [m].
  NeighborList(double skin, double width);

  // True when a particle has moved more than skin/2 since the last rebuild,
  // or when the list has never been built.
  bool stale(const Particles& p) const;
  // The same test for one particle (the integrator asks it as it goes).
  bool moved_too_far(std::size_t i, double x, double y) const {
    const double dx = x - x_built_[i], dy = y - y_built_[i];
    return dx * dx + dy * dy > 0.25 * skin_ * skin_;
  }

  // Wraps positions into [0, width), rebuilds the candidate pairs and carries
  // over the history of pairs that were touching. With `order`, the
  // particles are first put into the order of their cells along a Morton
  // curve (spatial_order.hpp), so that neighbours in space are neighbours in
  // memory, and *order receives the permutation (new slot s holds what was
  // in slot (*order)[s]) for the caller's own per-slot arrays.
  void rebuild(Particles& p, std::vector<std::int32_t>* order = nullptr);

  ContactPairs& pairs() { return pairs_; }
  const ContactPairs& pairs() const { return pairs_; }
  // The pairs of element e, entries element_pairs()[element_start()[e] ..
  // element_start()[e + 1]) in increasing pair order k: 2k where e is the
  // pair's first body i, 2k + 1 where it is the second body j (the index of
  // its BodyForce in pair_forces.hpp).
  const std::vector<std::int32_t>& element_start() const { return element_start_; }
  const std::vector<std::int32_t>& element_pairs() const { return element_pairs_; }
  // Rebuilds element_start/element_pairs from the pairs (after loading).
  void index_elements(std::size_t elements);

  // Positions at the last build (what moved_too_far compares with).
  const double* built_x() const { return x_built_.data(); }
  const double* built_y() const { return y_built_.data(); }
  double skin() const { return skin_; }
  double width() const { return width_; }
  long rebuild_count() const { return rebuilds_; }
  // Bytes held by the list (for the memory report of the benchmarks).
  std::size_t bytes() const;

 private:
  friend class StateCodec;  // state_io.cpp
  double skin_, width_;
  long rebuilds_ = 0;
  ContactPairs pairs_;
  std::vector<double> x_built_, y_built_;
  std::vector<std::int32_t> element_start_, element_pairs_;
  // Scratch reused across rebuilds.
  std::vector<std::int32_t> cell_start_, cell_items_;
  struct History {
    std::uint64_t key;
    double spring;
    ContactWarmStart warm;
  };
  std::vector<History> history_;
};

}  // namespace ovaldem
