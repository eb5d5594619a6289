// SPDX-License-Identifier: MIT
#pragma once
// Narrow phase and contact law over one block of candidate pairs: the bulk
// of a time step, batched so that the compiler vectorises it.
//
// A block is processed in passes over structure-of-arrays scratch that
// stays in the L1 cache: the geometry of every pair (disks: the closed form
// for all pairs at once; ovals: one pass over all pairs that tracks the
// touching pairs by one Newton step and tests the others against last
// step's separating axis, every pair each way and the answer selected, then
// the full common-normal search of collide_ellipse_ellipse for the few that
// pass could not settle, and in a mixed assembly the closed form for pairs
// of two disks; the auxiliary circles are the neighbour list's), then the
// contact law for the whole block, and where the law resists rolling its
// torques (rolling_law.hpp) in a pass of their own. Each pair's force goes to its own slot of
// PairForces, so blocks can run on any thread in any order and give the
// same bits (the per-element sums come later, in a fixed order: world.cpp).
//
// The passes that vectorise are compiled for AVX-512, AVX2 and the
// baseline x86-64, and the CPU picks one at run time (simd.hpp); all give
// the same results.

#include <array>
#include <cstdint>
#include <vector>

#include "solver/contact_law.hpp"
#include "solver/neighbor_list.hpp"
#include "solver/pair_results.hpp"
#include "solver/particles.hpp"

namespace ovaldem::solver {

// What a block reports: the first of its pairs whose geometry is no longer
// valid (its overlap beyond the ratio of its depth limit), the energy its
// contacts dissipated, and, on request, its share of the Love-Weber sums,
// of the elastic energy and of the overlaps.
struct PairBlockResult {
  std::int64_t runaway = -1;       // pair index, -1: none
  double runaway_overlap = 0.0;    // [m]
  double runaway_depth = 0.0;      // its ContactGeometry::depth_limit [m]
  ContactLosses dissipated;        // [J] (energy.hpp)
  std::array<double, 4> stress{};  // xx, yy, xy, yx sums of F (x) branch
  double elastic = 0.0;            // [J], the rolling springs' included
  double rolling_energy = 0.0;     // [J], the rolling springs' alone
  double overlap_sum = 0.0;        // [m], over the pairs in contact
  int contacts = 0;
  double depth_ratio = 0.0;  // the largest overlap / depth limit (the guard's measure)
};

// Structure-of-arrays scratch of one block, per thread, reused from block
// to block: each pair's centre offset and contact geometry by its position
// m in the block. Flags are doubles, as wide as the data: the loops that
// mix narrower types with doubles do not vectorise (GCC 12).
struct PairScratch {
  static constexpr std::size_t N = kPairBlock;
  alignas(64) double dx[N], dy[N];
  alignas(64) double overlap[N], nx[N], ny[N], ax[N], ay[N], bx[N], by[N];
  alignas(64) double depth[N];                         // ContactGeometry::depth_limit where in contact, else 0
  alignas(64) double touch[N];                         // 1: in contact this step
  alignas(64) double was_touching[N];                  // ovals: 1 where in contact at the last step
  alignas(64) double loss_n[N], loss_t[N], loss_s[N];  // ContactForce's dissipated energies
  alignas(64) double fn[N];                            // the normal force where in contact, else 0
  alignas(64) double loss_r[N];                        // rolling resistance: its dissipated energy
  alignas(64) double search[N];                        // ovals: 1 where only the full search can tell
};

struct PairForceJob {
  const Particles& particles;
  ContactPairs& pairs;
  PairForces& forces;
  const ContactLaw& law;
  double dt;
  double width;                      // periodic cell width [m] (ContactPairs::wrap)
  double max_overlap_ratio;          // a contact's overlap over its depth limit that stops the run
  Particles::Shapes shapes;          // of the assembly: which narrow phase runs
  bool stress;                       // accumulate F (x) branch over pairs with a free element
  bool energy;                       // sum the elastic energy and the overlaps, and the largest depth ratio
  PairGeometry* geometry = nullptr;  // where to keep each pair's geometry, if anywhere
};

// Pairs [begin, end) with end - begin <= kPairBlock.
void pair_forces_block(const PairForceJob& job, std::size_t begin, std::size_t end, PairScratch& scratch,
                       PairBlockResult& result);

}  // namespace ovaldem::solver
