#pragma once
// Narrow phase and contact law over one block of candidate pairs: the bulk
// of a time step, batched so that the compiler vectorises it.
//
// A block is processed in passes over structure-of-arrays scratch that
// stays in the L1 cache: the geometry of every pair (disks: the closed form
// for all pairs at once; ovals: auxiliary circles, then the touching pairs
// tracked by one Newton step together, the others tested against last
// step's separating axis together, and only what is left through the full
// common-normal search of collide_ellipse_ellipse), then the contact law for
// the whole block. Each pair's force goes to its own slot of PairForces, so
// blocks can run on any thread in any order and give the same bits (the
// per-element sums come later, in a fixed order: world.cpp).
//
// The passes that vectorise are compiled twice, for AVX2 and for the
// baseline x86-64 (Debian's has no AVX2), and the CPU picks at load time
// (function multiversioning); both give the same results, since neither
// contracts multiply-adds (-ffp-contract=off) and the operations are the
// same IEEE operations in the same order.

#include <array>
#include <cstdint>
#include <vector>

#include "solver/contact_law.hpp"
#include "solver/neighbor_list.hpp"
#include "solver/particles.hpp"

namespace ovaldem {

// Pairs per block: the scratch of a block (about 25 kB) fits in L1.
constexpr std::size_t kPairBlock = 128;

// The forces of the last step, per pair and body: body_forces[2k] acts on
// the pair's first body i, body_forces[2k + 1] on its second body j (the
// same force reversed, with its own torque), so that an element's sum reads
// one record per pair and needs no branch.
struct BodyForce {
  double fx, fy, torque;  // [N], [N m] per unit thickness
};
using PairForces = std::vector<BodyForce>;

// What a block reports: the first of its pairs whose overlap passed the
// blow-up limit, and its share of the Love-Weber sums.
struct PairBlockResult {
  std::int64_t runaway = -1;        // pair index, -1: none
  double runaway_overlap = 0.0;     // [m]
  std::array<double, 4> stress{};   // xx, yy, xy, yx sums of F (x) branch
};

// Structure-of-arrays scratch of one block, per thread, reused from block
// to block. Geometry by position m in the block; the lists hold positions.
struct PairScratch {
  static constexpr std::size_t N = kPairBlock;
  alignas(64) double dx[N], dy[N];
  alignas(64) double overlap[N], nx[N], ny[N], ax[N], ay[N], bx[N], by[N];
  alignas(64) std::int32_t touch[N];  // 1: in contact this step
  // Ovals: positions of the tracked (touching last step), checked (not
  // touching) and searched pairs, and the tracked pairs' results by their
  // place in `tracked`.
  std::int32_t tracked[N], checked[N], searched[N];
  alignas(64) double kind[N];         // ovals: what the pair needs (pair_forces.cpp)
  alignas(64) double tracked_gap[N];  // track_ellipse_contact's gap (NaN: needs the search)
  alignas(64) double warm[5][N];      // nx, ny, inv_sa, inv_sb, inv_g2
  alignas(64) double geometry[7][N];  // overlap, nx, ny, ax, ay, bx, by
  alignas(64) double gap[N];          // checked pairs: the gap along last step's axis
};

struct PairForceJob {
  const Particles& particles;
  ContactPairs& pairs;
  PairForces& forces;  // 2 per pair
  const ContactLaw& law;
  double dt;
  double overlap_limit;  // [m]
  bool disks_only;       // every element a disk: the closed form only
  bool stress;           // accumulate F (x) branch over pairs with a free element
};

// Pairs [begin, end) with end - begin <= kPairBlock.
void pair_forces_block(const PairForceJob& job, std::size_t begin, std::size_t end,
                       PairScratch& scratch, PairBlockResult& result);

}  // namespace ovaldem
