// SPDX-License-Identifier: MIT
// Determinism: the paper's 1000-disk free fall run twice gives the same
// state hash, bit for bit.

#include <gtest/gtest.h>

#include "solver/measures.hpp"
#include "solver/scenes.hpp"

namespace ovaldem::solver {
namespace {

std::uint64_t free_fall_hash(std::uint64_t seed, long steps) {
  AssemblySpec spec;
  spec.seed = seed;
  World world = make_free_fall(WorldParams{}, spec);
  world.run(steps);
  return state_hash(world.particles());
}

TEST(Determinism, SameInputGivesBitIdenticalState) {
  const long steps = 60000;  // 0.12 s: the first layers have landed and collide
  const std::uint64_t a = free_fall_hash(7, steps);
  const std::uint64_t b = free_fall_hash(7, steps);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, free_fall_hash(8, steps));  // the hash does see the state
}

}  // namespace
}  // namespace ovaldem::solver
