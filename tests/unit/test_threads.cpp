// SPDX-License-Identifier: MIT
// Threads change nothing: the same input gives a bit-identical state for
// 1, 2, 3 and 4 threads (world.hpp: per-pair and per-element slots, sums
// over blocks in block order). Checked on a sheared oval specimen (plates,
// glued layers, the Love-Weber stress) and on a free fall of the paper's
// 1000 ovals (many neighbour-list rebuilds and spatial re-sorts, and the
// pair list the last rebuild left), and on the sheared ovals with rolling
// resistance.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

#include "helpers.hpp"
#include "solver/measures.hpp"
#include "solver/scenes.hpp"
#include "solver/shear_test.hpp"
#include "solver/simd.hpp"
#include "solver/specimen.hpp"

namespace ovaldem::solver {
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

const Specimen& oval_specimen() { return test::small_dense_specimen(200, 0.5); }

// With `rolling`, both laws resist rolling (rolling_law.hpp), with a dashpot.
Outcome shear_with(int threads, long steps, bool rolling = false) {
  World world = oval_specimen().world;
  world.set_threads(threads);
  if (rolling) {
    ContactParams contact = world.params().contact, wall = world.params().wall;
    contact.rolling = wall.rolling = {0.2, 2.25 * contact.kn * 0.04, 1e-4};
    world.set_contact(contact);
    world.set_wall(wall);
  }
  ShearParams p;
  p.strain_rate = 2.0;  // fast, so that the neighbour list is rebuilt on the way
  ShearTest test(world, p);
  for (long s = 0; s < steps; ++s) test.step(s % 100 == 0);
  const ShearSample& last = test.sample();
  return {state_hash(std::as_const(world).particles()), bits(last.tau), bits(last.sigma_v_top), bits(last.syy),
          world.neighbors().rebuild_count()};
}

TEST(Threads, ShearedOvalsAreBitIdenticalForAnyThreadCount) {
  const Outcome one = shear_with(1, 4000);
  EXPECT_GE(one.rebuilds, 3);  // the lists were rebuilt while shearing
  for (int threads : {2, 3, 4}) EXPECT_EQ(shear_with(threads, 4000), one) << threads << " threads";
}

TEST(Threads, ShearedOvalsWithRollingResistanceAreBitIdenticalForAnyThreadCount) {
  const Outcome one = shear_with(1, 3000, true);
  EXPECT_NE(one, shear_with(1, 3000));  // (the rolling resistance changed the run)
  for (int threads : {2, 3}) EXPECT_EQ(shear_with(threads, 3000, true), one) << threads << " threads";
}

// What a free fall leaves: the state hash and the last rebuild's pairs.
struct FreeFall {
  std::uint64_t hash;
  ContactPairs pairs;
};

FreeFall free_fall_with(int threads) {
  AssemblySpec spec;
  spec.flatness = 0.5;
  World world = make_free_fall(WorldParams{}, spec);
  world.set_threads(threads);
  world.run(40000);  // the first layers land; dozens of rebuilds, several re-sorts
  EXPECT_GE(world.neighbors().rebuild_count(), 17);
  return {state_hash(std::as_const(world).particles()), world.neighbors().pairs()};
}

// The pair search of a rebuild runs on the threads, each over a range of
// elements: the joined list must be the one-thread list entry for entry
// (the state hash cannot see the order of pairs that are apart).
TEST(Threads, FreeFallOfOvalsIsBitIdenticalForAnyThreadCount) {
  const FreeFall one = free_fall_with(1);
  ASSERT_GT(one.pairs.size(), 200u);
  for (int threads : {2, 3}) {
    const FreeFall many = free_fall_with(threads);
    EXPECT_EQ(many.hash, one.hash) << threads << " threads";
    EXPECT_EQ(many.pairs.i, one.pairs.i) << threads << " threads";
    EXPECT_EQ(many.pairs.j, one.pairs.j) << threads << " threads";
    EXPECT_EQ(many.pairs.wrap, one.pairs.wrap) << threads << " threads";
    EXPECT_EQ(many.pairs.spring, one.pairs.spring) << threads << " threads";
    EXPECT_EQ(many.pairs.touching, one.pairs.touching) << threads << " threads";
    EXPECT_EQ(many.pairs.warm_nx, one.pairs.warm_nx) << threads << " threads";
    EXPECT_EQ(many.pairs.warm_inv_g2, one.pairs.warm_inv_g2) << threads << " threads";
  }
}

// The SIMD levels (simd.hpp) give the same bits: this binary run again with
// OVALDEM_SIMD set to each level the CPU has prints the sheared specimen's
// outcome, and all must agree.
TEST(Simd, PrintOutcome) {
  if (!std::getenv("OVALDEM_PRINT_OUTCOME")) GTEST_SKIP() << "run by Simd.LevelsGiveTheSameBits";
  // Without and with rolling resistance (its pass is a kernel of its own).
  const Outcome o = shear_with(2, 1500), r = shear_with(2, 1500, true);
  std::printf("outcome %s %016llx %016llx %016llx %016llx rolling %016llx %016llx\n", simd::name(simd::level()),
              static_cast<unsigned long long>(o.hash), static_cast<unsigned long long>(o.tau),
              static_cast<unsigned long long>(o.sigma_v), static_cast<unsigned long long>(o.syy),
              static_cast<unsigned long long>(r.hash), static_cast<unsigned long long>(r.tau));
}

TEST(Simd, LevelsGiveTheSameBits) {
  char self[4096];
  const ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
  ASSERT_GT(length, 0);
  self[length] = '\0';
  std::string first;
  int levels = 0;
  for (simd::Level level : {simd::Level::kBaseline, simd::Level::kAvx2, simd::Level::kAvx512}) {
    if (static_cast<int>(level) > static_cast<int>(simd::level())) break;  // the CPU has no such
    const std::string command = std::string("OVALDEM_PRINT_OUTCOME=1 OVALDEM_SIMD=") + simd::name(level) + " " + self +
                                " --gtest_filter=Simd.PrintOutcome 2>&1";
    FILE* child = popen(command.c_str(), "r");
    ASSERT_NE(child, nullptr);
    char line[512];
    std::string outcome;
    while (std::fgets(line, sizeof line, child))
      if (std::strncmp(line, "outcome ", 8) == 0) outcome = line;
    ASSERT_EQ(pclose(child), 0) << command;
    ASSERT_EQ(outcome.rfind(std::string("outcome ") + simd::name(level), 0), 0u) << outcome;
    const std::string bits = outcome.substr(outcome.find(' ', 8));
    if (first.empty()) first = bits;
    EXPECT_EQ(bits, first) << simd::name(level);
    ++levels;
  }
  EXPECT_GE(levels, 1);
  std::printf("%d SIMD levels agree (this CPU: %s)\n", levels, simd::name(simd::level()));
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
}  // namespace ovaldem::solver
