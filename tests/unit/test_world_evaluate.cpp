// SPDX-License-Identifier: MIT
// World::evaluate (solver/world.hpp): the contact forces at the present
// positions without a step. They are the next step's forces and stress bit
// for bit; the world, its saved state and the run that goes on are the
// same bits as without the evaluation; and where an element has moved
// beyond half the skin, the evaluation finds the contact the list lacks.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "helpers.hpp"
#include "solver/shear_test.hpp"
#include "solver/state_io.hpp"
#include "temp_dir.hpp"

namespace ovaldem::solver {
namespace {

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The state file of `world` and `test`, as bytes.
std::string saved(const World& world, const ShearTest& test, const test::TempDir& dir) {
  const std::filesystem::path path = dir.path() / "state";
  save_state(path.string(), world, &test);
  return file_bytes(path);
}

ShearParams fast_shear() {
  ShearParams p;
  p.strain_rate = 2.0;  // fast, so that the neighbour list is rebuilt on the way
  return p;
}

// Sheared ovals, evaluated before every step: each evaluation's forces and
// stress are those the step then takes (where the step keeps the list), and
// the run is bit for bit the run that was never evaluated, its state file
// included, also at the steps where the list was stale.
TEST(Evaluate, GivesTheNextStepsForcesAndLeavesTheRunAsItWas) {
  const test::TempDir dir("ovaldem_evaluate");
  World evaluated = test::small_dense_specimen(100, 0.5).world, plain = evaluated;
  ShearTest shear_evaluated(evaluated, fast_shear()), shear_plain(plain, fast_shear());
  int compared = 0, stale = 0;
  for (long s = 0; s < 4000; ++s) {
    const std::string before = s % 100 == 0 ? saved(evaluated, shear_evaluated, dir) : "";
    const World::Evaluation e = evaluated.evaluate();
    if (s % 100 == 0) {
      ASSERT_TRUE(saved(evaluated, shear_evaluated, dir) == before) << "the evaluation changed the state, step " << s;
    }
    const long rebuilds = evaluated.neighbors().rebuild_count();
    shear_evaluated.step(true);  // (a measured step computes the stress)
    shear_plain.step(true);
    if (evaluated.neighbors().rebuild_count() != rebuilds) {
      ++stale;  // the step rebuilt (and may have re-sorted) the list the evaluation rebuilt on its own
      continue;
    }
    const PairForces& f = evaluated.pair_forces();
    ASSERT_EQ(e.forces.fx, f.fx) << "step " << s;
    ASSERT_EQ(e.forces.fy, f.fy) << "step " << s;
    ASSERT_EQ(e.forces.torque, f.torque) << "step " << s;
    ASSERT_EQ(e.stress.xx, evaluated.stress().xx) << "step " << s;
    ASSERT_EQ(e.stress.yy, evaluated.stress().yy) << "step " << s;
    ASSERT_EQ(e.stress.xy, evaluated.stress().xy) << "step " << s;
    ++compared;
  }
  EXPECT_GE(stale, 3);  // evaluations at stale lists were among them
  EXPECT_GT(compared, 3900);
  EXPECT_TRUE(saved(evaluated, shear_evaluated, dir) == saved(plain, shear_plain, dir))
      << "the evaluated run's state differs from the plain run's";
}

// Two disks three skins apart: the list built by a step has no pair. One
// moved onto the other from outside, they overlap by delta: the evaluation
// finds the contact at Fn = kn delta (at rest, the dashpot idle), and the
// world's list is left for the next step to rebuild.
TEST(Evaluate, FindsTheContactOfAnElementMovedBeyondTheSkin) {
  const WorldParams w = test::no_gravity();
  const double r = 1.5e-3, delta = 2e-6;
  Particles p;
  p.add(0.030, 0.05, 0.0, r, r, w.density, w.thickness);
  p.add(0.030 + 2 * r + 3 * w.skin, 0.05, 0.0, r, r, w.density, w.thickness);
  World world(w, std::move(p));
  world.step();
  ASSERT_EQ(world.neighbors().pairs().size(), 0u);
  world.particles().x[world.slot_of(1)] = 0.030 + 2 * r - delta;
  const World::Evaluation e = world.evaluate();
  ASSERT_EQ(e.pairs.size(), 1u);
  const double kn = w.contact.kn;
  EXPECT_NEAR(e.geometry.overlap[0], delta, 1e-15);
  EXPECT_NEAR(std::abs(e.forces.fx[0]), kn * delta, 1e-9 * kn * delta);
  EXPECT_EQ(world.neighbors().pairs().size(), 0u);
  world.step();  // the step's rebuild finds the pair, and the same force
  ASSERT_EQ(world.neighbors().pairs().size(), 1u);
  EXPECT_EQ(world.pair_forces().fx[0], e.forces.fx[0]);
}

}  // namespace
}  // namespace ovaldem::solver
