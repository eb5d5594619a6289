// SPDX-License-Identifier: MIT
// Periodic wrap: a contact across the x boundary of the cell gives the same
// forces, step by step, as the same pair in the middle of the cell.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "helpers.hpp"
#include "solver/scenes.hpp"

namespace ovaldem::solver {
namespace {

// Two touching disks with a relative sliding velocity and spins, their
// midpoint at x = mid (wrapped into the cell).
World sliding_pair(double mid) {
  WorldParams w = test::no_gravity();
  Particles p;
  const double r1 = 1.4e-3, r2 = 1.7e-3, gap = -2e-6;  // overlapping by 2 um
  const double half = 0.5 * (r1 + r2 + gap);
  const double c = std::cos(0.6), s = std::sin(0.6);  // the line of centres is oblique
  auto wrap = [&](double x) { return x - w.width * std::floor(x / w.width); };
  p.add(wrap(mid - half * c), 0.05 - half * s, 0.0, r1, r1, w.density, w.thickness);
  p.add(wrap(mid + half * c), 0.05 + half * s, 0.0, r2, r2, w.density, w.thickness);
  p.vx[0] = 0.01;
  p.vy[0] = -0.02;
  p.omega[0] = 3.0;
  p.vx[1] = -0.015;
  p.omega[1] = -5.0;
  return World(w, std::move(p));
}

TEST(Periodic, ContactAcrossTheBoundaryMatchesTheInterior) {
  World inside = sliding_pair(0.04);
  World across = sliding_pair(0.0);  // the pair straddles x = 0 = width
  ASSERT_LT(std::as_const(across).particles().x[across.slot_of(1)], 0.01);
  ASSERT_GT(std::as_const(across).particles().x[across.slot_of(0)], 0.07);
  int loaded_steps = 0;
  for (int s = 0; s < 200; ++s) {
    inside.step({.net_forces = true});
    across.step({.net_forces = true});
    const World::NetForces& a = inside.net_forces();
    const World::NetForces& b = across.net_forces();
    const std::size_t a0 = inside.slot_of(0);
    const double scale = std::abs(a.fx[a0]) + std::abs(a.fy[a0]) + 1e-30;
    if (a.fx[a0] != 0.0) ++loaded_steps;
    for (int id = 0; id < 2; ++id) {  // elements by id: the worlds may store them apart
      const std::size_t i = inside.slot_of(id), j = across.slot_of(id);
      EXPECT_NEAR(a.fx[i], b.fx[j], 1e-9 * scale) << "step " << s;
      EXPECT_NEAR(a.fy[i], b.fy[j], 1e-9 * scale) << "step " << s;
      EXPECT_NEAR(a.torque[i], b.torque[j], 1e-9 * scale * 2e-3) << "step " << s;
    }
  }
  EXPECT_GE(loaded_steps, 5);  // the pair really was in contact
}

// The whole free-fall bed moved by half the cell: every contact that crossed
// the boundary is now interior and the other way round; forces must not care.
TEST(Periodic, ShiftedBedHasTheSameForces) {
  World world = make_free_fall(WorldParams{}, AssemblySpec{});
  world.run(60000);  // the lower layers have landed and are in contact
  World shifted = world;
  for (double& x : shifted.particles().x) x += 0.5 * world.params().width;
  world.step({.net_forces = true});
  shifted.step({.net_forces = true});
  const World::NetForces& a = world.net_forces();
  const World::NetForces& b = shifted.net_forces();
  double scale = 0.0;
  for (double fy : a.fy) scale = std::max(scale, std::abs(fy));
  int loaded = 0;
  for (std::int32_t id = 0; id < static_cast<std::int32_t>(a.fx.size()); ++id) {
    const std::size_t i = world.slot_of(id), j = shifted.slot_of(id);
    if (a.fx[i] != 0.0) ++loaded;
    EXPECT_NEAR(a.fx[i], b.fx[j], 1e-7 * scale) << "element " << id;
    EXPECT_NEAR(a.fy[i], b.fy[j], 1e-7 * scale) << "element " << id;
    EXPECT_NEAR(a.torque[i], b.torque[j], 1e-7 * scale * 1.8e-3) << "element " << id;
  }
  EXPECT_GT(loaded, 300);
  EXPECT_EQ(world.contact_count(), shifted.contact_count());
}

TEST(Periodic, ElementsLeavingTheCellReenterOnTheOtherSide) {
  WorldParams w = test::no_gravity();
  Particles p;
  p.add(0.079, 0.05, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
  p.vx[0] = 1.0;
  World world(w, std::move(p));
  world.run(2001);  // 4 mm to the right: x = 0.083 -> 0.003 after the wrap
  world.run(1);     // (positions are wrapped when the neighbour list rebuilds)
  const double x = world.particles().x[0];
  EXPECT_GE(x, 0.0);
  EXPECT_NEAR(x, 0.079 + 2002 * w.dt * 1.0 - w.width, 1e-12);
}

}  // namespace
}  // namespace ovaldem::solver
