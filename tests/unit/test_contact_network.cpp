// SPDX-License-Identifier: MIT
// The contact network of a state (solver/contact_network.hpp): forces of
// two bodies at rest against the contact law's closed form, the element
// stress of a loaded disk against its analytic value, periodic contacts,
// plates, and a network that leaves the world untouched.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "helpers.hpp"
#include "solver/contact_network.hpp"
#include "solver/measures.hpp"

namespace ovaldem::solver {
namespace {

// Two disks of radius r at rest on a horizontal line, overlapping by delta,
// the pair's midpoint at x = mid.
World resting_pair(double mid, double r, double delta) {
  const WorldParams w = test::no_gravity();
  Particles p;
  auto wrap = [&](double x) { return x - w.width * std::floor(x / w.width); };
  p.add(wrap(mid - (r - 0.5 * delta)), 0.05, 0.0, r, r, w.density, w.thickness);
  p.add(wrap(mid + (r - 0.5 * delta)), 0.05, 0.0, r, r, w.density, w.thickness);
  return World(w, std::move(p));
}

TEST(ContactNetwork, RestingPairGivesTheSpringForceAndTheAnalyticStress) {
  const double r = 1.5e-3, delta = 3e-6;
  const World world = resting_pair(0.04, r, delta);
  const ContactNetwork net = contact_network(world);
  ASSERT_EQ(net.contacts.size(), 1u);
  const Contact& c = net.contacts[0];
  const double kn = world.params().contact.kn;
  // At rest the dashpot is idle: Fn = kn delta, along the line of centres.
  EXPECT_NEAR(c.fn, kn * delta, 1e-9 * kn * delta);
  EXPECT_NEAR(c.ft, 0.0, 1e-12 * kn * delta);
  EXPECT_NEAR(c.overlap, delta, 1e-15);
  const double sign = c.i == 0 ? 1.0 : -1.0;  // the normal runs from i to j
  EXPECT_NEAR(c.nx, sign, 1e-12);
  EXPECT_NEAR(c.fx, -sign * kn * delta, 1e-9 * kn * delta);
  EXPECT_NEAR(c.x, 0.04, 1e-12);  // the contact point halves the overlap
  EXPECT_EQ(c.shift, 0.0);
  // sigma_xx = Fn (r - delta/2) / (pi r^2 t), the rest zero.
  const double expected = kn * delta * (r - 0.5 * delta) / (std::numbers::pi * r * r * world.params().thickness);
  for (int id = 0; id < 2; ++id) {
    const Stress2& s = net.stress[static_cast<std::size_t>(id)];
    EXPECT_NEAR(s.xx, expected, 1e-9 * expected);
    EXPECT_NEAR(s.yy, 0.0, 1e-9 * expected);
    EXPECT_NEAR(s.xy, 0.0, 1e-9 * expected);
    EXPECT_NEAR(s.mean(), 0.5 * expected, 1e-9 * expected);
    EXPECT_NEAR(s.deviatoric(), 0.5 * expected, 1e-9 * expected);
    EXPECT_NEAR(net.force[static_cast<std::size_t>(id)], kn * delta, 1e-9 * kn * delta);
  }
  EXPECT_NEAR(net.fx[0], -kn * delta, 1e-9 * kn * delta);
  EXPECT_NEAR(net.fx[1], kn * delta, 1e-9 * kn * delta);
}

TEST(ContactNetwork, PeriodicContactGoesToTheImageAndMatchesTheInterior) {
  const double r = 1.5e-3, delta = 3e-6;
  const World inside = resting_pair(0.04, r, delta);
  const World across = resting_pair(0.0, r, delta);  // straddles x = 0 = W
  const ContactNetwork a = contact_network(inside), b = contact_network(across);
  ASSERT_EQ(b.contacts.size(), 1u);
  const Contact& c = b.contacts[0];
  const double w = across.params().width;
  EXPECT_EQ(std::abs(c.shift), w);
  // From i's centre, in the cell, to j's image outside it: the length of
  // the pair, not across the cell.
  const double ix = c.x - (r - 0.5 * delta) * c.nx;
  EXPECT_GE(ix, 0.0);
  EXPECT_LT(ix, w);
  EXPECT_TRUE(c.jx < 0.0 || c.jx >= w);
  EXPECT_NEAR(std::abs(c.jx - ix), 2 * r - delta, 1e-12);
  EXPECT_NEAR(c.fn, a.contacts[0].fn, 1e-9 * a.contacts[0].fn);
  for (std::size_t id = 0; id < 2; ++id) EXPECT_NEAR(b.stress[id].xx, a.stress[id].xx, 1e-9 * a.stress[id].xx);
}

TEST(ContactNetwork, PlateContactsCarryTheElementsLoad) {
  WorldParams params = test::no_gravity();
  Particles p;
  const double a = 2e-3, b = 1e-3, delta = 2e-6;
  p.add(0.04, b - delta, 0.0, a, b, params.density, params.thickness);  // an oval lying on the floor
  World world(params, std::move(p));
  world.bottom().active = true;
  world.bottom().y = 0.0;
  const ContactNetwork net = contact_network(world);
  ASSERT_EQ(net.contacts.size(), 1u);
  const Contact& c = net.contacts[0];
  EXPECT_EQ(c.j, kBottomPlateId);
  const double kn = params.wall.kn;
  EXPECT_NEAR(c.fn, kn * delta, 1e-6 * kn * delta);
  EXPECT_NEAR(c.fy, kn * delta, 1e-6 * kn * delta);  // pushes the element up
  EXPECT_NEAR(c.y, 0.0, 0.6 * delta);                // on the floor line
  // sigma_yy = Fn (centre height - contact height) / (pi a b t), the only
  // component: compressive.
  const Stress2& s = net.stress[0];
  EXPECT_NEAR(s.yy, kn * delta * (b - 0.5 * delta) / (std::numbers::pi * a * b * params.thickness), 1e-3 * s.yy);
  EXPECT_NEAR(s.xx, 0.0, 1e-9 * s.yy);
}

TEST(ContactNetwork, LeavesTheWorldAsItWas) {
  World world = resting_pair(0.03, 1.5e-3, 3e-6);
  const std::uint64_t before = state_hash(world.particles());
  const long steps = world.step_count();
  (void)contact_network(world);
  EXPECT_EQ(state_hash(world.particles()), before);
  EXPECT_EQ(world.step_count(), steps);
}

}  // namespace
}  // namespace ovaldem::solver
