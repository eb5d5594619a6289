// SPDX-License-Identifier: MIT
// The force pass over a block of pairs (pair_forces.hpp) takes a short cut
// for a block's tail of pairs that were apart at the last step (the list
// keeps each block's touching pairs first): a pass that only tests last
// step's separating axis, and no contact law beyond the block's last
// contact. Each pair must come out as the full passes leave it, bit for
// bit: the same pairs with a touching pair last, so that the whole block
// runs the full passes, are the reference.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "solver/pair_forces.hpp"

namespace ovaldem::solver {
namespace {

// The paper's oval (equivalent diameter 3 mm, flatness 0.5).
const double kA = 1.5e-3 * std::sqrt(2.0), kB = 1.5e-3 / std::sqrt(2.0);
constexpr double kCellWidth = 0.5;  // [m] periodic cell, far wider than the row of pairs

enum class Kind {
  kTouching,       // in contact last step and now: tracked
  kApart,          // apart along last step's axis (the line of centres)
  kAxisFails,      // apart, but last step's axis no longer separates them: full search
  kNewlyTouching,  // apart last step, overlapping now: full search, then the law
};

struct Block {
  Particles p;
  ContactPairs pairs;
};

// The support half-width along x of the oval turned by `tilt`.
double half_width(double tilt) { return std::hypot(kA * std::cos(tilt), kB * std::sin(tilt)); }

// Pair k of `kinds` for each k of `order`, in that order: two fresh
// elements side by side along x, at a height, tilt and gap of pair k's own
// (the same pair in any order), moving so that the law has rates to damp.
Block make_block(const std::vector<Kind>& kinds, const std::vector<std::size_t>& order) {
  Block b;
  for (const std::size_t k : order) {
    const double x = 0.01, y = 0.01 * static_cast<double>(k + 1);
    const double tilt = 0.01 * static_cast<double>(k);  // turns the support lines a little
    const double reach = 2.0 * half_width(tilt);
    const double spacing = kinds[k] == Kind::kTouching || kinds[k] == Kind::kNewlyTouching
                               ? reach - 1e-5
                               : reach + 1e-4 * static_cast<double>(1 + k % 3);
    b.p.add(x, y, tilt, kA, kB, 2650.0, 1.0);
    b.p.add(x + spacing, y, -tilt, kA, kB, 2650.0, 1.0);
    const std::size_t i = b.p.size() - 2;
    b.p.vx[i] = 0.01;
    b.p.vy[i + 1] = -0.02;
    b.p.omega[i] = 0.5;
    const double dx = b.p.x[i + 1] - b.p.x[i];
    ContactWarmStart warm{1.0, 0.0};  // the line of centres
    double spring = 0.0;
    if (kinds[k] == Kind::kAxisFails) warm = {0.0, 1.0};
    if (kinds[k] == Kind::kTouching) {
      const EllipsePose pi{b.p.m11[i], b.p.m12[i], b.p.m22[i], b.p.cos_t[i], b.p.sin_t[i]};
      const EllipsePose pj{b.p.m11[i + 1], b.p.m12[i + 1], b.p.m22[i + 1], b.p.cos_t[i + 1], b.p.sin_t[i + 1]};
      ContactGeometry g;
      EXPECT_TRUE(collide_ellipse_ellipse(dx, 0.0, pi, pj, warm, true, g));
      spring = 2e-7;
    }
    b.pairs.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(i + 1), 0, spring, warm,
                 kinds[k] == Kind::kTouching);
  }
  return b;
}

struct PairResult {
  double fx, fy, torque_i, torque_j, spring;
  std::uint8_t touching;
  ContactWarmStart warm;
};

// One block over all of the block's pairs; their results by pair.
std::vector<PairResult> run_block(Block& b) {
  PairForces forces;
  forces.resize(b.pairs.size());
  // The last step's forces, stale wherever the pass writes nothing.
  for (std::vector<double>* v : {&forces.fx, &forces.fy, &forces.torque})
    std::fill(v->begin(), v->end(), std::numeric_limits<double>::quiet_NaN());
  const ContactLaw law{ContactParams{}};
  PairScratch scratch;
  const PairForceJob job{b.p, b.pairs, forces, law, 1e-6, kCellWidth, 0.5, b.p.shapes(), false, false};
  PairBlockResult result;
  pair_forces_block(job, 0, b.pairs.size(), scratch, result);
  EXPECT_EQ(result.runaway, -1);
  const std::size_t M = b.pairs.size();
  std::vector<PairResult> out;
  for (std::size_t k = 0; k < M; ++k)
    out.push_back({forces.fx[k], forces.fy[k], forces.torque[k], forces.torque[M + k], b.pairs.spring[k],
                   b.pairs.touching[k], b.pairs.warm(k)});
  return out;
}

// The kinds with the touching pair first (a tail of 8 or more apart pairs
// takes the short cut) against the same kinds in reverse (none does).
void expect_tail_as_full_passes(const std::vector<Kind>& kinds) {
  ASSERT_EQ(kinds.front(), Kind::kTouching);
  ASSERT_GE(kinds.size(), 9u);
  std::vector<std::size_t> order(kinds.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  Block head_first = make_block(kinds, order);
  const std::vector<std::size_t> reversed(order.rbegin(), order.rend());
  Block head_last = make_block(kinds, reversed);
  const std::vector<PairResult> short_cut = run_block(head_first);
  const std::vector<PairResult> full = run_block(head_last);
  const std::size_t n = kinds.size();
  for (std::size_t k = 0; k < n; ++k) {
    const PairResult& a = short_cut[k];
    const PairResult& b = full[n - 1 - k];
    SCOPED_TRACE(::testing::Message() << "pair " << k << " of kind " << static_cast<int>(kinds[k]));
    // (== : a force of -0 from the law and a stored +0 are the same force.)
    EXPECT_EQ(a.fx, b.fx);
    EXPECT_EQ(a.fy, b.fy);
    EXPECT_EQ(a.torque_i, b.torque_i);
    EXPECT_EQ(a.torque_j, b.torque_j);
    EXPECT_EQ(a.spring, b.spring);
    EXPECT_EQ(a.touching, b.touching);
    EXPECT_EQ(a.warm.nx, b.warm.nx);
    EXPECT_EQ(a.warm.ny, b.warm.ny);
    EXPECT_EQ(a.warm.inv_sa, b.warm.inv_sa);
    EXPECT_EQ(a.warm.inv_sb, b.warm.inv_sb);
    EXPECT_EQ(a.warm.inv_g2, b.warm.inv_g2);
    const bool touches = kinds[k] == Kind::kTouching || kinds[k] == Kind::kNewlyTouching;
    EXPECT_EQ(a.touching, touches ? 1 : 0);
    EXPECT_EQ(a.fx != 0.0, touches);
  }
}

TEST(PairBlocks, ApartTailWithoutContactsGetsWhatTheFullPassesGive) {
  std::vector<Kind> kinds{Kind::kTouching};
  kinds.insert(kinds.end(), 7, Kind::kApart);
  kinds.push_back(Kind::kAxisFails);  // first of the tail: the short pass flags it
  kinds.insert(kinds.end(), 4, Kind::kApart);
  kinds.push_back(Kind::kAxisFails);
  expect_tail_as_full_passes(kinds);
}

TEST(PairBlocks, ApartTailWithANewContactGetsWhatTheFullPassesGive) {
  std::vector<Kind> kinds{Kind::kTouching};
  kinds.insert(kinds.end(), 7, Kind::kApart);
  kinds.insert(kinds.end(), 3, Kind::kApart);
  kinds.push_back(Kind::kNewlyTouching);  // the law must reach it
  kinds.insert(kinds.end(), 9, Kind::kApart);
  expect_tail_as_full_passes(kinds);
}

}  // namespace
}  // namespace ovaldem::solver
