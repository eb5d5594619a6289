// SPDX-License-Identifier: MIT
// The Verlet list's staleness (neighbor_list.hpp): it keeps the built pose
// in single precision, so the moves it allows must still be within skin/2
// of the pose as it was in double precision, wherever the specimen lies.

#include <gtest/gtest.h>

#include <cmath>

#include "solver/neighbor_list.hpp"
#include "solver/thread_pool.hpp"

namespace ovaldem::solver {
namespace {

constexpr double kSkin = 1e-4;    // [m]
constexpr double kWidth = 0.08;   // [m]
constexpr double kRadius = 1e-3;  // [m]

// Two disks apart at height y, and a list built over them.
struct Pair {
  Particles p;
  NeighborList list{kSkin, kWidth};
  explicit Pair(double y) {
    p.add(0.0101, y, 0.0, kRadius, kRadius, 2650.0, 1.0);
    p.add(0.0501, y, 0.0, kRadius, kRadius, 2650.0, 1.0);
    ThreadPool pool(1);
    list.rebuild(p, pool);
  }
};

TEST(NeighborList, AFreshListIsNotStale) {
  Pair near(0.05);
  EXPECT_FALSE(near.list.stale(near.p));
}

// Near the origin the rounding of a float is far below the skin: the list
// allows almost skin/2 of travel, and not more.
TEST(NeighborList, StaleJustBeyondHalfTheSkinNearTheOrigin) {
  Pair near(0.05);
  const double built = near.p.y[0];
  EXPECT_GT(near.list.moved_check(), 0.5 * kSkin * (1.0 - 1e-3));
  EXPECT_LE(near.list.moved_check(), 0.5 * kSkin);
  near.p.y[0] = built + 0.5 * kSkin * (1.0 - 1e-3);
  EXPECT_FALSE(near.list.stale(near.p));
  near.p.y[0] = built + 0.5 * kSkin * (1.0 + 1e-9);
  EXPECT_TRUE(near.list.stale(near.p));
}

// 300 m up, a float's spacing is 3e-5 m, comparable to the skin: a move of
// just over skin/2 from the true height must make the list stale, in either
// direction, even where the stored height was rounded towards it.
TEST(NeighborList, StaleWithinHalfTheSkinOfTheTrueBuiltPoseFarFromTheOrigin) {
  for (double y : {300.00001, 300.000017, 300.000023}) {
    Pair far(y);
    const double built = far.p.y[0];
    const double rounding = std::abs(static_cast<double>(static_cast<float>(built)) - built);
    EXPECT_GT(rounding, 1e-7) << y;  // the stored height is off
    EXPECT_LE(far.list.moved_check() + std::sqrt(2.0) * rounding, 0.5 * kSkin) << y;
    for (double sense : {-1.0, 1.0}) {
      far.p.y[0] = built + sense * 0.5 * kSkin * (1.0 + 1e-9);
      EXPECT_TRUE(far.list.stale(far.p)) << y << " moved " << sense;
    }
  }
}

}  // namespace
}  // namespace ovaldem::solver
