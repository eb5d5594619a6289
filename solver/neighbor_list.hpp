#pragma once
// Broad phase: a cell list over the auxiliary (bounding) circles, periodic in
// x, feeding a Verlet list of candidate pairs that is reused across steps
// until some particle has moved more than half the skin (paper section 2:
// "first, the judgement of contacts between the two auxiliary circles").
//
// The pair records also carry each contact's history (tangential spring and
// the last common normal), so the hot loop reads one contiguous array and
// does no lookups. History survives a rebuild by matching stable particle ids
// in one place: NeighborList::rebuild (STYLE.md habit 3).

#include <cstdint>
#include <vector>

#include "solver/collide.hpp"
#include "solver/particles.hpp"

namespace ovaldem {

struct PairRecord {
  std::int32_t i, j;   // particle slots; j's image near i is at x[j] + shift
  double shift;        // periodic image offset of j [m]: 0 or +-width
  double spring;       // tangential spring elongation [m] (contact_law.hpp)
  ContactWarmStart warm;  // last common normal i -> j and friends (ellipses)
  bool touching;          // in geometric contact at the last force evaluation
};

class NeighborList {
 public:
  // skin: extra distance [m] beyond touching auxiliary circles kept in the
  // list. width: periodic cell width [m].
  NeighborList(double skin, double width);

  // True when a particle has moved more than skin/2 since the last rebuild,
  // or when the list has never been built.
  bool stale(const Particles& p) const;

  // Wraps positions into [0, width), rebuilds the candidate pairs and carries
  // over the history of pairs that were touching.
  void rebuild(Particles& p);

  std::vector<PairRecord>& pairs() { return pairs_; }
  const std::vector<PairRecord>& pairs() const { return pairs_; }
  double skin() const { return skin_; }
  double width() const { return width_; }
  long rebuild_count() const { return rebuilds_; }

 private:
  friend class StateCodec;  // state_io.cpp
  double skin_, width_;
  long rebuilds_ = 0;
  std::vector<PairRecord> pairs_;
  std::vector<double> x_built_, y_built_;
  // Scratch reused across rebuilds.
  std::vector<std::int32_t> cell_start_, cell_items_;
};

}  // namespace ovaldem
