// SPDX-License-Identifier: MIT
// Energy: with dashpots and friction off, a pair of disks bouncing back and
// forth through the periodic cell keeps its kinetic energy over 100 impacts,
// and a pair pressed together its kinetic plus elastic energy at every step;
// with them on, the world's ledger (energy.hpp) accounts for what an impact,
// a sliding block and a stuck, ringing one lose, each against a measure it
// does not share; and the balance of a constant-volume shear closes.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "helpers.hpp"
#include "solver/measures.hpp"
#include "solver/shear_test.hpp"

namespace ovaldem::solver {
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
  World world = test::two_disks(w, 0.005, 0.012, 1.0, -1.5);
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
  std::printf("worst relative energy error over 100 impacts: %.3e at dt = 2e-6 s, %.3e at dt = 5e-7 s\n", paper_dt,
              fine_dt);
  EXPECT_LT(fine_dt, 5e-3);
  // At the paper's dt the phase errors add up to about 5% (5.1% here).
  EXPECT_LT(paper_dt, 0.06);
  EXPECT_GT(paper_dt, 4.0 * fine_dt);  // and shrink with the step: a discretisation error, not a leak
}

// A head-on impact of two disks without friction: what the pair's kinetic
// energy loses (velocities taken when they are apart, so exact) is what the
// ledger says the normal dashpot dissipated, and nothing else dissipates.
// The dashpot's force acts with the approach rate of the half step before
// (leapfrog), so the ledger counts its work with that rate instead of the
// step's mean one: an error of about eta_n dt (v_in^2 - v_out^2) / 4 per
// impact, 2.4% of this impact's loss at the paper's dt and first order in
// dt. In a quasi-static shear the normal dashpots dissipate under 1% of
// the work (ShearOf*), which bounds what this leaves in the balance.
double impact_ledger_error(double dt) {
  WorldParams w = test::no_gravity(dt);
  w.contact.friction_deg = 0.0;
  World world = test::two_disks(w, 0.020, 0.025, 0.5, -0.5);
  const double k0 = kinetic_energy(world.particles());
  bool touched = false;
  for (long s = 0; s < 200000; ++s) {
    world.step();
    touched = touched || world.contact_count() > 0;
    if (touched && world.contact_count() == 0) break;
  }
  EXPECT_TRUE(touched);
  const double lost = k0 - kinetic_energy(world.particles());
  const EnergyLedger& l = world.ledger();
  std::printf(
      "impact at dt %.0e s: kinetic energy lost %.6e J (%.1f%%), normal dashpot %.6e J, tangential %.1e, "
      "sliding %.1e; difference %.2e of the loss\n",
      dt, lost, 100.0 * lost / k0, l.dissipated.normal, l.dissipated.tangential, l.dissipated.sliding,
      (l.dissipated.normal - lost) / lost);
  EXPECT_GT(lost, 0.3 * k0);  // e ~ 0.69: half the energy goes
  EXPECT_EQ(l.dissipated.tangential, 0.0);
  EXPECT_EQ(l.dissipated.sliding, 0.0);
  return (l.dissipated.normal - lost) / lost;
}

TEST(Energy, ImpactLossIsTheNormalDashpotsDissipation) {
  const double paper_dt = impact_ledger_error(2e-6);
  const double fine_dt = impact_ledger_error(5e-7);
  EXPECT_LT(std::abs(paper_dt), 0.06);                     // measured: 4.3%
  EXPECT_LT(std::abs(fine_dt), 0.015);                     // 0.8%
  EXPECT_GT(std::abs(paper_dt), 3.0 * std::abs(fine_dt));  // shrinks with dt: discretisation, not a leak
}

// A block (a disk 3 mm across whose rotation is locked) settled on the
// bottom plate, Table 1, gravity on.
World block_on_the_plate() {
  WorldParams w;
  Particles p;
  const double r = 1.5e-3;
  p.add(0.04, r, 0.0, r, r, w.density, w.thickness);
  p.inv_inertia[0] = 0.0;
  World world(w, std::move(p));
  world.bottom().active = true;
  world.run(50000);
  return world;
}

// A block launched along the bottom plate slides to rest: its kinetic energy goes to the slider, and the
// slider's share is the Coulomb work mu m g times the distance slid.
TEST(Energy, SlidingBlockLosesItsKineticEnergyToTheSlider) {
  World world = block_on_the_plate();
  const WorldParams& w = world.params();
  world.particles().vx[0] = 0.05;
  world.reset_ledger();
  const double k0 = kinetic_energy(world.particles()), x0 = world.particles().x[0];
  world.run(20000);  // 40 ms: it stops after ~10 ms
  const Particles& q = world.particles();
  const double slid = q.x[0] + q.image[0] * w.width - x0;
  const double mu = std::tan(w.wall.friction_deg * std::numbers::pi / 180.0);
  const double coulomb = mu * q.mass[0] * std::abs(w.gravity_y) * slid;
  const EnergyLedger& l = world.ledger();
  std::printf(
      "sliding block: kinetic energy %.6e J, slider %.6e J, tangential dashpot %.2e J, normal %.2e J; "
      "mu m g x %.6e J (slid %.4f mm)\n",
      k0, l.dissipated.sliding, l.dissipated.tangential, l.dissipated.normal, coulomb, slid * 1e3);
  EXPECT_LT(kinetic_energy(q), 1e-5 * k0);  // at rest but for the ringing of its tangential spring
  EXPECT_NEAR(l.dissipated.total(), k0 - kinetic_energy(q), 1e-3 * k0);
  EXPECT_NEAR(l.dissipated.sliding, coulomb, 5e-3 * coulomb);
}

// The ledger's stored energy, step by step: two disks pressed head-on with
// no dashpot, no friction and no gravity hold kinetic (m v(n - 1/2).v(n +
// 1/2) / 2, energy.hpp) plus elastic energy to rounding at every step both
// ends of which touch, as the trapezoidal identity says for a linear
// spring. Kinetic energy taken as m v(n + 1/2)^2 / 2 instead would move
// the sum by order omega dt of the energy at each step.
TEST(Energy, AnUndampedPairHoldsItsEnergyToRoundingEveryStep) {
  WorldParams w = test::no_gravity(5e-7);  // a quarter of the paper's dt: some 60 steps of contact
  w.contact.eta_n = w.contact.eta_t = 0.0;
  w.contact.friction_deg = 0.0;
  World world = test::two_disks(w, 0.020, 0.0228, 0.4, -0.4);
  double before = -1.0, worst = 0.0, scale = 0.0;
  int steps_in_contact = 0;
  for (long s = 0; s < 20000; ++s) {
    world.step({.energy = true});
    if (world.contact_count() == 0) {
      if (steps_in_contact > 0) break;  // the impact is over
      continue;
    }
    const double now = world.energy().kinetic + world.energy().elastic;
    if (before >= 0.0) {
      worst = std::max(worst, std::abs(now - before));
      ++steps_in_contact;
    }
    before = now;
    scale = std::max(scale, now);
  }
  std::printf("undamped pair: %d steps in contact, worst step change of kinetic + elastic %.2e of %.4e J\n",
              steps_in_contact, worst / scale, scale);
  ASSERT_GT(steps_in_contact, 40);
  EXPECT_LT(worst, 1e-12 * scale);
}

// A block resting on the bottom plate, nudged too gently to slide: its contact sticks and rings, and what its
// kinetic energy was goes to the tangential dashpot alone (m v^2 / 2,
// measured apart from the ledger, within 1%).
TEST(Energy, AStuckRingingContactLosesItsEnergyToTheTangentialDashpot) {
  World world = block_on_the_plate();
  const WorldParams& w = world.params();
  const double m = world.particles().mass[0];
  const double omega = std::sqrt(w.wall.kt / m);
  const double limit = std::tan(w.wall.friction_deg * std::numbers::pi / 180.0) * m * std::abs(w.gravity_y);
  const double v = 0.2 * limit / (m * omega);  // peak spring force a fifth of the Coulomb limit
  world.particles().vx[0] = v;
  world.particles().vy[0] = 0.0;
  world.reset_ledger();
  const double k0 = 0.5 * m * v * v;
  const double decay = 2.0 * m / w.wall.eta_t;  // e-folding time of the ringing's amplitude
  world.run(std::lround(8.0 * decay / w.dt));
  const EnergyLedger& l = world.ledger();
  const double left = kinetic_energy(world.particles()) / k0;
  std::printf(
      "stuck contact: m v^2 / 2 %.6e J, tangential dashpot %.6e J (%+.3f%%), sliding %.1e J, normal %.1e J, "
      "kinetic energy left %.1e of it\n",
      k0, l.dissipated.tangential, 100.0 * (l.dissipated.tangential / k0 - 1.0), l.dissipated.sliding,
      l.dissipated.normal, left);
  EXPECT_LT(left, 1e-3);                 // rung down: what is left is under a tenth of the tolerance
  EXPECT_EQ(l.dissipated.sliding, 0.0);  // it never slid
  EXPECT_NEAR(l.dissipated.tangential, k0, 0.01 * k0);
}

// Constant-volume shear of a small specimen to 2%, gravity on: the balance
// closes within 1% at every sample after the first tenth. Each large term
// is more than 1% of the work in, so that leaving any out, or getting its
// sign wrong, would break the closure.
void expect_shear_balances(double flatness) {
  World world = test::small_dense_specimen(150, flatness).world;
  ShearParams sp;
  sp.final_strain = 0.02;
  ShearTest test(world, sp);
  std::vector<ShearSample> samples;
  for (long k = 0; !test.done(); ++k) {
    test.step(k % 500 == 0);
    if (k % 500 == 0) samples.push_back(test.sample());
  }
  ASSERT_GT(samples.size(), 20u);
  double worst = 0.0;
  for (std::size_t k = samples.size() / 10; k < samples.size(); ++k)
    worst = std::max(worst, std::abs(samples[k].energy_balance_error));
  const ShearSample& e = samples.back();
  const ShearSample& e0 = samples.front();
  const double work = e.plate_work + e.gravity_work;
  std::printf(
      "flatness %.1f, gamma %.3f: plate work %.4e J, gravity %.3e J; elastic %.4e -> %.4e J, kinetic %.2e J; "
      "dissipated: normal %.3e, tangential %.3e, sliding %.4e J; balance error %.2e at the end, worst %.2e\n",
      flatness, e.gamma, e.plate_work, e.gravity_work, e0.elastic_energy, e.elastic_energy, e.kinetic_energy,
      e.dissipated_normal, e.dissipated_tangential, e.dissipated_sliding, e.energy_balance_error, worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(e.dissipated_sliding, 0.01 * work);
  EXPECT_GT(std::abs(e.elastic_energy - e0.elastic_energy), 0.01 * work);
  EXPECT_GT(e.plate_work, 0.0);
}

TEST(Energy, ShearOfDisksBalancesWithinOnePercent) { expect_shear_balances(1.0); }
TEST(Energy, ShearOfOvalsBalancesWithinOnePercent) { expect_shear_balances(0.5); }

}  // namespace
}  // namespace ovaldem::solver
