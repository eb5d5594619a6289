// SPDX-License-Identifier: MIT
// A disk on the bottom plate: static overlap under gravity, and the Coulomb
// slider on an incline (gravity tilted by alpha, rotation locked so the disk
// behaves as a block: it sticks while tan(alpha) < tan(phi_mu), slides at it).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers.hpp"

namespace ovaldem::solver {
namespace {

constexpr double kG = 9.81;

World disk_on_plate(double alpha, bool lock_rotation) {
  WorldParams w;
  w.gravity_x = kG * std::sin(alpha);
  w.gravity_y = -kG * std::cos(alpha);
  Particles p;
  const double r = 1.5e-3;
  p.add(0.04, r, 0.0, r, r, w.density, w.thickness);
  if (lock_rotation) p.inv_inertia[0] = 0.0;
  World world(w, std::move(p));
  world.bottom().active = true;
  return world;
}

TEST(PlateContact, StaticOverlapIsWeightOverStiffness) {
  World world = disk_on_plate(0.0, false);
  world.run(50000);  // 0.1 s: the wall contact (zeta ~0.09) is long at rest
  const Particles& p = world.particles();
  const double overlap = p.semi_major[0] - (p.y[0] - world.bottom().y);
  const double expected = p.mass[0] * kG / world.params().wall.kn;
  std::printf("overlap %.6e m, m g / kn %.6e m\n", overlap, expected);
  EXPECT_NEAR(overlap, expected, 1e-3 * expected);
  EXPECT_NEAR(-world.bottom().fy, p.mass[0] * kG, 1e-3 * p.mass[0] * kG);
}

TEST(PlateContact, SticksBelowTheCoulombLimit) {
  const double mu = std::tan(27.0 * M_PI / 180.0);
  const double alpha = std::atan(0.8 * mu);
  World world = disk_on_plate(alpha, true);
  // The tangential dashpot is light (zeta_t ~ 4e-4): the spring's ringing
  // decays over ~0.05 s, so wait 0.5 s before measuring.
  world.run(250000);
  const double x_settled = world.particles().x[0];
  world.run(25000);
  const double creep = std::abs(world.particles().x[0] - x_settled);
  const double ratio = world.bottom().fx / -world.bottom().fy;
  std::printf("stick: creep %.3e m over 0.05 s, Ft/Fn %.6f (tan alpha %.6f)\n", creep, ratio, std::tan(alpha));
  EXPECT_LT(creep, 1e-12);
  EXPECT_NEAR(ratio, std::tan(alpha), 5e-3 * std::tan(alpha));
}

TEST(PlateContact, SlidesAtTheCoulombLimit) {
  const double mu = std::tan(27.0 * M_PI / 180.0);
  const double alpha = std::atan(1.2 * mu);
  World world = disk_on_plate(alpha, true);
  world.run(10000);  // past the first bounce
  const double v0 = world.particles().vx[0], t0 = world.time();
  world.run(10000);
  const double accel = (world.particles().vx[0] - v0) / (world.time() - t0);
  const double expected = kG * (std::sin(alpha) - mu * std::cos(alpha));
  const double ratio = world.bottom().fx / -world.bottom().fy;
  std::printf("slide: Ft/Fn %.6f (tan phi_mu %.6f), acceleration %.5f m/s^2 (analytic %.5f)\n", ratio, mu, accel,
              expected);
  EXPECT_NEAR(ratio, mu, 5e-3 * mu);
  EXPECT_NEAR(accel, expected, 5e-3 * expected);
}

}  // namespace
}  // namespace ovaldem::solver
