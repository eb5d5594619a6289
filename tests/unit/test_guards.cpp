// SPDX-License-Identifier: MIT
// The guards stop a run for a reason they name: a contact whose overlap has
// passed the guard's share of the depth at which its geometry fails
// (WorldParams::max_overlap_ratio), between two elements or against a
// plate; and energy from nowhere in a shear (ShearParams::max_energy_error).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "helpers.hpp"
#include "solver/shear_test.hpp"

namespace ovaldem::solver {
namespace {

// Steps until the world throws; returns the message ("" if it never does).
std::string run_until_stopped(World& world, long steps) {
  try {
    world.run(steps);
  } catch (const NumericalBlowup& e) {
    return e.what();
  }
  return "";
}

// Two elements driven into each other far faster than any shear drives
// them: at 100 m/s each the kinetic energy would press two 3 mm disks 2.4 mm
// deep against kn = 6.6e7 N/m, beyond half their depth limit ra + rb.
World head_on(double flatness, double speed) {
  WorldParams w = test::no_gravity(2e-7);
  Particles p;
  const double a = 1.5e-3 / std::sqrt(flatness), b = 1.5e-3 * std::sqrt(flatness);
  p.add(0.030, 0.05, 0.3, a, b, w.density, w.thickness);
  p.add(0.030 + 2.0 * a + 1e-4, 0.05, 1.2, a, b, w.density, w.thickness);
  p.vx[0] = speed;
  p.vx[1] = -speed;
  return World(w, std::move(p));
}

TEST(Guards, ADeepPairStopsTheRunNamingThePairAndTheGuard) {
  for (const double flatness : {1.0, 0.5}) {
    World world = head_on(flatness, 100.0);
    const std::string why = run_until_stopped(world, 20000);
    std::printf("flatness %.1f: %s\n", flatness, why.c_str());
    EXPECT_NE(why.find("contact geometry no longer valid"), std::string::npos);
    EXPECT_NE(why.find("elements 0 and 1"), std::string::npos);
    EXPECT_NE(why.find("guard.max_overlap_ratio"), std::string::npos);
  }
}

TEST(Guards, APairWithinTheGuardsLimitRunsOn) {
  // A tenth of the speed: a hundredth of the energy, a tenth of the depth.
  World world = head_on(0.5, 10.0);
  EXPECT_EQ(run_until_stopped(world, 20000), "");
}

TEST(Guards, AnElementDrivenThroughAPlateStops) {
  WorldParams w = test::no_gravity(2e-7);
  Particles p;
  p.add(0.04, 2e-3, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
  p.vy[0] = -100.0;  // would press it 1.7 mm deep, past half its 1.5 mm radius
  World world(w, std::move(p));
  world.bottom().active = true;
  const std::string why = run_until_stopped(world, 20000);
  std::printf("%s\n", why.c_str());
  EXPECT_NE(why.find("element 0 and a plate"), std::string::npos);
  EXPECT_NE(why.find("its centre reaches the plate"), std::string::npos);
}

TEST(Guards, ALargerRatioLetsTheSamePairGoDeeper) {
  // The key is honoured: at 0.9 the head-on pair of the first test, at the
  // speed that stopped it at 0.5, is stopped later or not at all.
  World strict = head_on(1.0, 100.0);
  long strict_steps = 0;
  try {
    for (; strict_steps < 20000; ++strict_steps) strict.step();
  } catch (const NumericalBlowup&) {
  }
  WorldParams w = strict.params();
  w.max_overlap_ratio = 0.9;
  Particles p = head_on(1.0, 100.0).particles();
  World lenient(w, std::move(p));
  long lenient_steps = 0;
  try {
    for (; lenient_steps < 20000; ++lenient_steps) lenient.step();
  } catch (const NumericalBlowup&) {
  }
  EXPECT_LT(strict_steps, 20000);
  EXPECT_GT(lenient_steps, strict_steps);
}

// Kinetic energy given to a shearing specimen from outside, as a bug in the
// integrator or a blow-up would: the next sample stops the shear.
TEST(Guards, EnergyFromNowhereStopsTheShear) {
  World world = test::small_dense_specimen(100, 1.0).world;
  ShearParams sp;
  sp.final_strain = 0.01;
  ShearTest test(world, sp);
  for (long k = 0; k < 5000; ++k) test.step(k % 500 == 0);  // sound: no guard
  EXPECT_LT(std::abs(test.sample().energy_balance_error), 0.01);
  for (std::size_t i = 0; i < world.particles().size(); ++i)
    if (world.particles().layer[i] == kFree) world.particles().vy[i] += 0.5;
  std::string why;
  try {
    for (long k = 0; k < 1000; ++k) test.step(k % 500 == 0);
  } catch (const NumericalBlowup& e) {
    why = e.what();
  }
  std::printf("%s\n", why.c_str());
  EXPECT_NE(why.find("energy from nowhere"), std::string::npos);
  EXPECT_NE(why.find("guard.max_energy_error"), std::string::npos);
}

// The guard at its threshold: energy given to the specimen at one sample,
// measured as the guard's ratio by the balance's own terms (created over
// all the energy in play, energy.hpp) with the guard off, then the same
// shear with the limit 5% above that ratio runs on and 5% below stops.
double created_share(World world, double limit, std::string& why) {
  ShearParams sp;
  sp.final_strain = 0.01;
  sp.max_energy_error = limit;
  ShearTest test(world, sp);
  for (long k = 0; k < 5000; ++k) test.step(k % 500 == 0);
  for (std::size_t i = 0; i < world.particles().size(); ++i)
    if (world.particles().layer[i] == kFree) world.particles().vy[i] += 0.02;
  try {
    for (long k = 0; k < 501; ++k) test.step(k % 500 == 0);
  } catch (const NumericalBlowup& e) {
    why = e.what();
  }
  const ShearSample& s = test.sample();
  const EnergyState& e0 = test.state().energy0;
  const double taken = (s.elastic_energy - e0.elastic) + (s.kinetic_energy - e0.kinetic) + s.dissipated_normal +
                       s.dissipated_tangential + s.dissipated_sliding;
  const double in_play = e0.elastic + std::abs(e0.kinetic) + std::abs(s.plate_work) + std::abs(s.gravity_work);
  return (taken - s.plate_work - s.gravity_work) / in_play;
}

TEST(Guards, TheEnergyGuardStopsJustAboveItsLimitAndNotBelow) {
  const World world = test::small_dense_specimen(100, 1.0).world;
  std::string why;
  const double share = created_share(world, 1e9, why);
  ASSERT_EQ(why, "");
  std::printf("energy given at one sample: %.4f of the energy in play\n", share);
  ASSERT_GT(share, 0.01);  // well above the balance's own error
  created_share(world, 1.05 * share, why);
  EXPECT_EQ(why, "") << "stopped with the limit above what was created";
  created_share(world, 0.95 * share, why);
  EXPECT_NE(why.find("energy from nowhere"), std::string::npos) << "ran on with the limit below what was created";
}

}  // namespace
}  // namespace ovaldem::solver
