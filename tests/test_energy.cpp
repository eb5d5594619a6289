// With dashpots and friction off, a pair of disks bouncing back and forth
// through the periodic cell keeps its kinetic energy over 100 impacts.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "helpers.hpp"
#include "solver/measures.hpp"

namespace ovaldem {
namespace {

// Leapfrog is symplectic, so the energy does not drift; but each impact
// starts at a random phase of the step grid, leaving an error of order
// (omega dt)^2 that adds up like a random walk. At the paper's dt
// (omega dt ~ 0.19 for this pair) that walk reaches a few percent over 100
// impacts; at dt/4 it stays well inside 0.5%.
double worst_energy_error(double dt, int* impacts_out) {
  WorldParams w = test::no_gravity(dt);
  w.contact.eta_n = w.contact.eta_t = 0.0;
  w.contact.friction_deg = 0.0;
  w.width = 0.02;  // short flights between impacts
  Particles p;
  p.add(0.005, 0.05, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
  p.add(0.012, 0.05, 0.0, 1.2e-3, 1.2e-3, w.density, w.thickness);
  p.vx[0] = 1.0;
  p.vx[1] = -1.5;
  World world(w, std::move(p));
  const double e0 = kinetic_energy(world.particles());
  int impacts = 0;
  bool touching = false;
  double worst = 0.0;
  for (long s = 0; s < 5000000 && impacts < 100; ++s) {
    world.step();
    const bool now = world.contact_count() > 0;
    if (touching && !now) {
      ++impacts;
      worst = std::max(worst, std::abs(kinetic_energy(world.particles()) / e0 - 1.0));
    }
    touching = now;
  }
  *impacts_out = impacts;
  return worst;
}

TEST(Energy, ElasticPairConservesEnergyOver100Impacts) {
  int impacts = 0;
  const double paper_dt = worst_energy_error(2e-6, &impacts);
  ASSERT_EQ(impacts, 100);
  const double fine_dt = worst_energy_error(5e-7, &impacts);
  ASSERT_EQ(impacts, 100);
  std::printf("worst relative energy error over 100 impacts: %.3e at dt = 2e-6 s, %.3e at dt = 5e-7 s\n",
              paper_dt, fine_dt);
  EXPECT_LT(fine_dt, 5e-3);
  // At the paper's dt the phase errors add up to about 5% (5.1% here).
  EXPECT_LT(paper_dt, 0.06);
  EXPECT_GT(paper_dt, 4.0 * fine_dt);  // and shrink with the step: a discretisation error, not a leak
}

}  // namespace
}  // namespace ovaldem
