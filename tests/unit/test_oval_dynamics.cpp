// SPDX-License-Identifier: MIT
// Oval elements in the world: resting and falling flat on a plate, momentum
// and energy in a collision, action and reaction with consistent torques.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "helpers.hpp"
#include "solver/collide.hpp"
#include "solver/measures.hpp"

namespace ovaldem::solver {
namespace {

constexpr double kG = 9.81;
// The paper's oval: equivalent diameter 3 mm, flatness 0.5 (long and short
// diameters d*sqrt(2) and d/sqrt(2)).
const double kA = 1.5e-3 * std::sqrt(2.0), kB = 1.5e-3 / std::sqrt(2.0);

TEST(OvalDynamics, MassAndInertiaOfTheEllipse) {
  Particles p;
  p.add(0.0, 0.0, 0.3, kA, kB, 2650.0, 1.0);
  EXPECT_NEAR(p.mass[0], test::disk_mass(3e-3), 1e-15);  // same area as the 3 mm disk
  EXPECT_NEAR(p.inertia[0], p.mass[0] * (kA * kA + kB * kB) / 4.0, 1e-20);
}

TEST(OvalDynamics, FlatOvalOnPlateHasStaticOverlapWeightOverStiffness) {
  WorldParams w;
  Particles p;
  p.add(0.04, kB, 0.0, kA, kB, w.density, w.thickness);
  World world(w, std::move(p));
  world.bottom().active = true;
  world.run(50000);
  const Particles& q = world.particles();
  const double overlap = kB - q.y[0];
  const double expected = q.mass[0] * kG / w.wall.kn;
  std::printf("oval overlap %.6e m, m g / kn %.6e m, theta %.3e rad\n", overlap, expected, q.theta[0]);
  EXPECT_NEAR(overlap, expected, 1e-3 * expected);
}

// Released at 30 degrees on a frictional plate, the oval falls over towards
// lying flat: its weight's lever about the support point tips it, it passes
// through theta = 0 with its centre at height b, and rocks on. The paper's
// law has no rolling resistance (the contact point rolls without slip, so
// neither dashpot does work), so the rocking keeps its amplitude.
TEST(OvalDynamics, TiltedOvalFallsOverToLieFlatAndRocks) {
  WorldParams w;
  Particles p;
  const double tilt = 30.0 * std::numbers::pi / 180.0;
  const double half_height =
      std::sqrt(kA * kA * std::sin(tilt) * std::sin(tilt) + kB * kB * std::cos(tilt) * std::cos(tilt));
  p.add(0.04, half_height, tilt, kA, kB, w.density, w.thickness);
  World world(w, std::move(p));
  world.bottom().active = true;
  const Particles& q = world.particles();
  double flat_time = -1.0, height_when_flat = 0.0, late_amplitude = 0.0;
  for (long s = 0; s < 1000000; ++s) {  // 2 s
    const double before = q.theta[0];
    world.step();
    if (flat_time < 0.0 && before > 0.0 && q.theta[0] <= 0.0) {
      flat_time = world.time();
      height_when_flat = q.y[0];
    }
    if (world.time() > 1.5) late_amplitude = std::max(late_amplitude, std::abs(q.theta[0]));
  }
  std::printf(
      "flat after %.4f s at height %.6e m (b = %.6e m); amplitude after 1.5 s %.4f rad "
      "(released at %.4f)\n",
      flat_time, height_when_flat, kB, late_amplitude, tilt);
  ASSERT_GT(flat_time, 0.0);
  EXPECT_LT(flat_time, 0.1);
  EXPECT_NEAR(height_when_flat, kB, 1e-6);  // lying on its flat side
  EXPECT_NEAR(late_amplitude, tilt, 0.05 * tilt);
}

double linear_momentum_x(const Particles& p) { return p.mass[0] * p.vx[0] + p.mass[1] * p.vx[1]; }
double linear_momentum_y(const Particles& p) { return p.mass[0] * p.vy[0] + p.mass[1] * p.vy[1]; }
// About the origin, from positions after the step and half-step velocities
// (the leapfrog pairing that is conserved exactly).
double angular_momentum(const Particles& p) {
  double l = 0.0;
  for (std::size_t i = 0; i < 2; ++i)
    l += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + p.inertia[i] * p.omega[i];
  return l;
}

struct CollisionResult {
  double px, py, l, energy;
};

// An oblique, off-centre collision of two ovals (frictionless, undamped):
// the normal force makes both spin.
CollisionResult oval_collision(double dt) {
  WorldParams w = test::no_gravity(dt);
  w.contact.eta_n = w.contact.eta_t = 0.0;
  w.contact.friction_deg = 0.0;
  Particles p;
  p.add(0.036, 0.050, 0.4, kA, kB, w.density, w.thickness);
  p.add(0.044, 0.0515, 2.0, kA * 1.1, kB * 1.1, w.density, w.thickness);
  p.vx[0] = 0.3;
  p.vy[0] = 0.05;
  p.omega[0] = 2.0;
  p.vx[1] = -0.25;
  p.omega[1] = -1.0;
  World world(w, std::move(p));
  const Particles& q = world.particles();
  world.step();
  const double px0 = linear_momentum_x(q), py0 = linear_momentum_y(q);
  const double l0 = angular_momentum(q), e0 = kinetic_energy(q);
  int contact_steps = 0;
  for (long s = 0; s < static_cast<long>(0.03 / dt); ++s) {
    world.step();
    contact_steps += world.contact_count();
  }
  EXPECT_GT(contact_steps, 10);         // they did collide
  EXPECT_EQ(world.contact_count(), 0);  // and separated
  const double pscale = std::abs(q.mass[0] * q.vx[0]) + std::abs(q.mass[1] * q.vx[1]);
  return {(linear_momentum_x(q) - px0) / pscale, (linear_momentum_y(q) - py0) / pscale,
          (angular_momentum(q) - l0) / std::abs(l0), kinetic_energy(q) / e0 - 1.0};
}

TEST(OvalDynamics, CollisionConservesMomentumAndEnergy) {
  const CollisionResult paper = oval_collision(2e-6);
  const CollisionResult fine = oval_collision(5e-7);
  std::printf("dt 2e-6: momentum %.2e %.2e, angular %.2e, energy %.3e; dt 5e-7: energy %.3e\n", paper.px, paper.py,
              paper.l, paper.energy, fine.energy);
  for (const CollisionResult& r : {paper, fine}) {
    EXPECT_LT(std::abs(r.px), 1e-9);
    EXPECT_LT(std::abs(r.py), 1e-9);
    EXPECT_LT(std::abs(r.l), 1e-9);
  }
  EXPECT_LT(std::abs(paper.energy), 5e-3);
  EXPECT_LT(std::abs(fine.energy), 5e-3);
}

TEST(OvalDynamics, PairForcesAreEqualAndOppositeWithTorquesAboutTheContactPoint) {
  WorldParams w = test::no_gravity();
  Particles before;
  before.add(0.04, 0.05, 0.7, kA, kB, w.density, w.thickness);
  before.add(0.04, 0.05, -0.4, kA, kB, w.density, w.thickness);
  auto pose = [&](std::size_t i) {
    return EllipsePose{before.m11[i], before.m12[i], before.m22[i], before.cos_t[i], before.sin_t[i]};
  };
  // Place the second oval along a 20-degree line of centres, 2 um into contact.
  const double ex = std::cos(0.35), ey = std::sin(0.35);
  double lo = 0.0, hi = 2.0 * kA;
  ContactGeometry g{};
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    ContactWarmStart w{ex, ey};
    (collide_ellipse_ellipse(mid * ex, mid * ey, pose(0), pose(1), w, true, g) ? lo : hi) = mid;
  }
  const double dx = (lo - 2e-6) * ex, dy = (lo - 2e-6) * ey;
  before.x[1] += dx;
  before.y[1] += dy;
  ContactWarmStart start{ex, ey};
  ASSERT_TRUE(collide_ellipse_ellipse(dx, dy, pose(0), pose(1), start, true, g));

  Particles p = before;
  p.vx[1] = -0.01;
  p.omega[0] = 1.5;
  World world(w, std::move(p));
  world.step({.net_forces = true});
  const World::NetForces& q = world.net_forces();
  ASSERT_EQ(world.contact_count(), 1);
  EXPECT_NEAR(q.fx[0], -q.fx[1], 1e-12 * std::abs(q.fx[0]));
  EXPECT_NEAR(q.fy[0], -q.fy[1], 1e-12 * std::abs(q.fx[0]));
  const double scale = std::hypot(q.fx[0], q.fy[0]) * kA;
  EXPECT_NEAR(q.torque[0], g.ax * q.fy[0] - g.ay * q.fx[0], 1e-12 * scale);
  EXPECT_NEAR(q.torque[1], g.bx * q.fy[1] - g.by * q.fx[1], 1e-12 * scale);
  EXPECT_GT(std::abs(q.torque[0]), 1e-3 * scale);  // ovals: the normal force has a lever
  // Independently of the contact geometry above: the torques conserve angular
  // momentum about the origin, and the force's line of action that torque 0
  // implies ((c - r0) x F = torque 0) runs through the lens where the two
  // ellipses overlap, found by testing points of the line against each
  // ellipse's own equation.
  const double fx = q.fx[0], fy = q.fy[0], f = std::hypot(fx, fy);
  const double l_total =
      q.torque[0] + q.torque[1] + (before.x[0] * fy - before.y[0] * fx) - (before.x[1] * fy - before.y[1] * fx);
  EXPECT_NEAR(l_total, 0.0, 1e-12 * scale);
  auto inside = [&](std::size_t i, double x, double y) {
    const double c = std::cos(before.theta[i]), sn = std::sin(before.theta[i]);
    const double u = c * (x - before.x[i]) + sn * (y - before.y[i]),
                 v = -sn * (x - before.x[i]) + c * (y - before.y[i]);
    return (u / kA) * (u / kA) + (v / kB) * (v / kB) <= 1.0;
  };
  // The foot of the perpendicular from r0 to the line, then along it.
  const double arm = q.torque[0] / f;  // signed distance of the line from r0
  const double x_foot = before.x[0] + arm * fy / f, y_foot = before.y[0] - arm * fx / f;
  int in_both = 0;
  for (int k = -100000; k <= 100000; ++k) {
    const double s = 2.0 * kA * k / 100000.0;
    const double x = x_foot + s * fx / f, y = y_foot + s * fy / f;
    in_both += inside(0, x, y) && inside(1, x, y);
  }
  std::printf("line of action through the overlap for %d of 200001 points (spacing %.1e m)\n", in_both, 2.0 * kA / 1e5);
  EXPECT_GT(in_both, 0);
}

TEST(OvalDynamics, StackedOvalsRestOnEachOther) {
  WorldParams w;
  Particles p;
  p.add(0.04, kB, 0.0, kA, kB, w.density, w.thickness);
  p.add(0.04, 3.0 * kB + 1e-6, 0.0, kA, kB, w.density, w.thickness);
  World world(w, std::move(p));
  world.bottom().active = true;
  world.run(149999);
  world.step({.net_forces = true});  // 0.3 s
  const Particles& q = world.particles();
  const World::NetForces& f = world.net_forces();
  ASSERT_EQ(world.contact_count(), 1);
  const double weight_top = q.mass[1] * kG;
  // The top oval carries its weight through the pair contact...
  EXPECT_NEAR(f.fy[1], weight_top, 1e-3 * weight_top);
  // ...the lower one passes it on: pair force + plate reaction = its weight + the top's.
  EXPECT_NEAR(-world.bottom().fy, weight_top + q.mass[0] * kG, 1e-3 * weight_top);
  EXPECT_NEAR(f.fy[0] + world.bottom().fy, -weight_top, 1e-3 * weight_top);
  EXPECT_LT(kinetic_energy(q), 1e-12);
}

// An assembly of disks and ovals: a pair of two disks takes the closed form
// of collide_disk_disk, as in an assembly of disks only (the ellipse kernels
// leave such pairs to it: pair_forces.cpp), so the two disks' collision goes
// the same, bit for bit, beside an oval that touches neither. And the oval
// moving into a disk is a contact of the ellipse kernels: they touch, and
// the normal force pushes them apart along x.
TEST(OvalDynamics, MixedAssemblyGivesPairsOfDisksTheClosedForm) {
  const WorldParams w = test::no_gravity();
  auto world_of = [&](bool with_oval) {
    Particles p;
    p.add(0.020, 0.05, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
    p.add(0.023, 0.05, 0.0, 1.2e-3, 1.2e-3, w.density, w.thickness);  // 0.3 mm apart: they meet after ~1500 steps
    p.vx[0] = 0.1;
    if (with_oval) {
      p.add(0.060, 0.05, 0.4, kA, kB, w.density, w.thickness);
      p.add(0.064, 0.05, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
      p.vx[2] = 0.2;
    }
    return World(w, std::move(p));
  };
  World disks = world_of(false), mixed = world_of(true);
  ASSERT_EQ(mixed.particles().shapes(), Particles::Shapes::kMixed);
  auto slot_of = [](const World& world, int id) {
    const std::vector<std::int32_t>& ids = world.particles().id;
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  };
  bool oval_touched = false;
  for (int s = 0; s < 2000; ++s) {
    disks.step();
    mixed.step();
    for (int id : {0, 1}) {
      const std::size_t a = slot_of(disks, id), b = slot_of(mixed, id);
      ASSERT_EQ(disks.particles().x[a], mixed.particles().x[b]) << "element " << id << ", step " << s;
      ASSERT_EQ(disks.particles().vx[a], mixed.particles().vx[b]) << "element " << id << ", step " << s;
    }
    oval_touched = oval_touched || mixed.contact_count() > disks.contact_count();
  }
  EXPECT_TRUE(oval_touched);
  const Particles& q = mixed.particles();
  EXPECT_LT(q.vx[slot_of(mixed, 2)], 0.2);  // the disk it ran into slowed the oval
  EXPECT_GT(q.vx[slot_of(mixed, 3)], 0.0);  // and pushed the disk on
}

}  // namespace
}  // namespace ovaldem::solver
