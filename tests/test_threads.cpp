// Threads change nothing: the same input gives a bit-identical state for
// 1, 2, 3 and 4 threads (world.hpp: per-pair and per-element slots, sums
// over blocks in block order). Checked on a sheared oval specimen (plates,
// glued layers, the Love-Weber stress) and on a free fall of the paper's
// 1000 ovals (many neighbour-list rebuilds and spatial re-sorts).

#include <gtest/gtest.h>

#include <cstring>

#include "solver/measures.hpp"
#include "solver/scenes.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"

namespace ovaldem {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// What a run leaves: the state hash and the measured boundary loads.
struct Outcome {
  std::uint64_t hash;
  std::uint64_t tau, sigma_v, syy;
  long rebuilds;
  bool operator==(const Outcome&) const = default;
};

const Specimen& oval_specimen() {
  static const Specimen specimen = [] {
    WorldParams w;
    w.width = 0.03;
    PreparationParams p;
    p.assembly.count = 200;
    p.assembly.flatness = 0.5;
    p.deposition_friction_deg = 5.0;
    return prepare_specimen(w, p);
  }();
  return specimen;
}

Outcome shear_with(int threads, long steps) {
  World world = oval_specimen().world;
  world.set_threads(threads);
  ShearParams p;
  p.strain_rate = 2.0;  // fast, so that the neighbour list is rebuilt on the way
  ShearTest test(world, p);
  for (long s = 0; s < steps; ++s) test.step(s % 100 == 0);
  const ShearSample& last = test.sample();
  return {state_hash(std::as_const(world).particles()), bits(last.tau), bits(last.sigma_v_top),
          bits(last.syy), world.neighbors().rebuild_count()};
}

TEST(Threads, ShearedOvalsAreBitIdenticalForAnyThreadCount) {
  const Outcome one = shear_with(1, 4000);
  EXPECT_GE(one.rebuilds, 3);  // the lists were rebuilt while shearing
  for (int threads : {2, 3, 4}) EXPECT_EQ(shear_with(threads, 4000), one) << threads << " threads";
}

std::uint64_t free_fall_with(int threads) {
  AssemblySpec spec;
  spec.flatness = 0.5;
  World world = make_free_fall(WorldParams{}, spec);
  world.set_threads(threads);
  world.run(40000);  // the first layers land; dozens of rebuilds, several re-sorts
  EXPECT_GE(world.neighbors().rebuild_count(), 17);
  return state_hash(std::as_const(world).particles());
}

TEST(Threads, FreeFallOfOvalsIsBitIdenticalForAnyThreadCount) {
  const std::uint64_t one = free_fall_with(1);
  for (int threads : {2, 3}) EXPECT_EQ(free_fall_with(threads), one) << threads << " threads";
}

TEST(Threads, ThreadCountIsValidated) {
  World world = make_free_fall(WorldParams{}, AssemblySpec{});
  EXPECT_THROW(world.set_threads(0), std::invalid_argument);
  world.set_threads(2);
  EXPECT_EQ(world.threads(), 2);
  const World copy = world;  // a copy keeps the count, with a pool of its own
  EXPECT_EQ(copy.threads(), 2);
}

}  // namespace
}  // namespace ovaldem
