// SPDX-License-Identifier: MIT
// Stress-controlled cyclic simple shear at constant volume (loading
// cyclic-stress): the servo makes tau on the top boundary follow its target,
// the height stays put, and a larger cyclic stress ratio liquefies a loose
// specimen in fewer cycles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include "helpers.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"

namespace ovaldem::solver {
namespace {

// 200 disks, loosely deposited (the material's 27 deg), at 1 kgf/cm2.
class StressControl : public ::testing::Test {
 protected:
  static PreparationParams loose_specimen() {
    PreparationParams p;
    p.assembly.count = 200;
    p.deposition_friction_deg = 27.0;
    p.sigma_v0 = 98066.5;
    return p;
  }
  static void SetUpTestSuite() { specimen_ = &test::cached_specimen(loose_specimen()); }
  static ShearParams cycles_of(double csr, int cycles) {
    ShearParams s;
    s.loading = ShearParams::Loading::kCyclicStress;
    s.csr = csr;
    s.frequency = 2.0;
    s.cycles = cycles;
    s.sigma_v0 = 98066.5;
    return s;
  }
  static const Specimen* specimen_;
};
const Specimen* StressControl::specimen_ = nullptr;

// The servo's test at a cyclic stress well below what this loose specimen
// carries: at csr 0.1 it nears its strength within the first quarter cycle
// (tau stalls near 7 kPa and the specimen may collapse), so whether tau
// followed depended on the one trajectory's luck (a rebuild limit of
// 0.2499 instead of 0.25 skin^2 gave an error of 112%).
constexpr double kCsr = 0.05;

TEST_F(StressControl, TauFollowsASineWithinFivePercentAndTheHeightStays) {
  World world = specimen_->world;
  const double area = world.params().width * world.params().thickness;
  ShearTest test(world, cycles_of(kCsr, 1));
  const double height = world.top().y;
  const double amplitude = kCsr * 98066.5;
  double worst = 0.0, sum2 = 0.0;
  long n = 0;
  while (!test.done()) {
    test.step();
    const double t = test.cycle_time();
    if (t <= 0.0) continue;  // the take-up of the preparation's residual shear stress
    const double tau = -world.top().boundary_fx() / area;
    const double error = std::abs(tau - amplitude * std::sin(2.0 * M_PI * 2.0 * t));
    worst = std::max(worst, error);
    sum2 += error * error;
    ++n;
    ASSERT_EQ(world.top().y, height);
  }
  std::printf("first cycle of csr %.2f at 2 Hz: |tau - target| at most %.2f%% of the amplitude, rms %.2f%%\n", kCsr,
              100.0 * worst / amplitude, 100.0 * std::sqrt(sum2 / n) / amplitude);
  EXPECT_LT(worst, 0.05 * amplitude);
  EXPECT_NEAR(test.cycles_done(), 1.0, 1e-6);
}

// The servo reads tau filtered: unfiltered, the plate speed it sets in one
// step moves the next step's tau at once through the Voigt dashpots of the
// contacts on the glued layer, by more than the error it answered when
// servo_gain H sum(eta) / (W sigma_v0) > 1, and the loop rings at the step's
// own frequency (the 1000-disk case at the default gain did, and its energy
// balance failed within gamma 0.1%). At four times the default gain, over
// the take-up and a tenth of a cycle, the unfiltered servo must ring (its
// tau jumps, step to step, by more than 1% of sigma_v0 rms) and the
// filtered one must not (below 0.05%) and close the energy balance to 1%
// of the energy moved (in by the plates and gravity, dissipated).
TEST_F(StressControl, TheFilteredServoDoesNotRingAtTheStepFrequency) {
  struct Outcome {
    double jump_rms;     // of tau from step to step, over sigma_v0
    double balance;      // |work in - energy taken| over the energy moved, at the end
    bool guard_stopped;  // the energy guard stopped the shear
  };
  auto run = [&](double filter_time) {
    World world = specimen_->world;
    const double area = world.params().width * world.params().thickness;
    ShearParams p = cycles_of(kCsr, 1);
    p.servo_gain = 80.0;
    p.servo_filter_time = filter_time;
    ShearTest test(world, p);
    const long steps = std::lround((ShearTest::kTakeUpTime + 0.05) / world.params().dt);
    double last = -world.top().boundary_fx() / area, sum2 = 0.0, balance = 0.0;
    long k = 0;
    bool stopped = false;
    for (; k < steps && !stopped; ++k) {
      try {
        test.step(k % 100 == 0);
      } catch (const NumericalBlowup&) {
        stopped = true;
      }
      const double tau = -world.top().boundary_fx() / area;
      sum2 += (tau - last) * (tau - last);
      last = tau;
      if (k % 100 == 0 && k > 0 && !stopped) {
        const ShearSample& e = test.sample();
        const double work_in = e.plate_work + e.gravity_work;
        const double moved = std::abs(e.plate_work) + std::abs(e.gravity_work) + e.dissipated_normal +
                             e.dissipated_tangential + e.dissipated_sliding;
        balance = std::abs(e.energy_balance_error * work_in) / moved;
      }
    }
    return Outcome{std::sqrt(sum2 / static_cast<double>(k)) / 98066.5, balance, stopped};
  };
  const Outcome unfiltered = run(0.0), filtered = run(ShearParams{}.servo_filter_time);
  std::printf(
      "servo gain 80 /s: tau's step-to-step jump rms %.4f%% of sigma_v0 unfiltered (%s), %.4f%% filtered "
      "(%.0e s), whose energy balance closes to %.2e\n",
      100.0 * unfiltered.jump_rms, unfiltered.guard_stopped ? "stopped by the energy guard" : "ran",
      100.0 * filtered.jump_rms, ShearParams{}.servo_filter_time, filtered.balance);
  EXPECT_GT(unfiltered.jump_rms, 0.01);
  EXPECT_FALSE(filtered.guard_stopped);
  EXPECT_LT(filtered.jump_rms, 5e-4);
  EXPECT_LT(filtered.balance, 0.01);
}

// The liquefaction curve falls: N_L at csr 0.35 is below N_L at 0.15, by
// the median over four specimens (seeds 1-4). One 200-disk specimen's N_L
// is one sample of a wide spread, whose order between two stress ratios
// a change in the order of the force sums alone can flip: at csr 0.25 and
// 0.35, N_L went 3.03 / 2.03 cycles under one order and 0.76 / 0.78 under
// another, and seed 2 gave 2.52 / 3.54. Over eight such specimens (four
// seeds, two orders) the medians were 6.3 and 1.3 cycles at 0.15 and 0.35
// in one order, and more than 10 and 0.69 in the other (two of its four
// specimens did not liquefy at 0.15). A specimen that does not liquefy in
// 10 cycles at 0.15 counts as +inf.
TEST_F(StressControl, ALargerCyclicStressRatioLiquefiesSooner) {
  constexpr double kLow = 0.15, kHigh = 0.35;
  constexpr int kCycles = 10;
  std::vector<double> by_sigma[2], by_strain[2];  // [csr] over the seeds (+inf: not liquefied)
  for (int seed = 1; seed <= 4; ++seed) {
    PreparationParams prep = loose_specimen();
    prep.assembly.seed = static_cast<std::uint64_t>(seed);
    const Specimen& specimen = test::cached_specimen(prep);
    for (int k = 0; k < 2; ++k) {
      const double csr = k == 0 ? kLow : kHigh;
      World world = specimen.world;
      ShearTest test(world, cycles_of(csr, kCycles));
      while (!test.done()) test.step();
      const double sigma_at = test.state().liquefied_sigma_at, strain_at = test.state().liquefied_strain_at;
      std::printf("seed %d, csr %.2f: N_L %.3f cycles (sigma_v <= 5%%), %.3f cycles (7.5%% double amplitude)\n", seed,
                  csr, sigma_at, strain_at);
      if (k == 1) {
        ASSERT_GT(sigma_at, 0.0) << "seed " << seed << " did not liquefy by sigma_v in " << kCycles << " cycles at csr "
                                 << csr;
        ASSERT_GT(strain_at, 0.0) << "seed " << seed << " did not reach 7.5% double amplitude in " << kCycles
                                  << " cycles at csr " << csr;
      }
      constexpr double kNever = std::numeric_limits<double>::infinity();
      by_sigma[k].push_back(sigma_at > 0.0 ? sigma_at : kNever);
      by_strain[k].push_back(strain_at > 0.0 ? strain_at : kNever);
    }
  }
  const double sigma_low = test::median(by_sigma[0]), sigma_high = test::median(by_sigma[1]);
  const double strain_low = test::median(by_strain[0]), strain_high = test::median(by_strain[1]);
  std::printf("median N_L at csr %.2f / %.2f: %.3f / %.3f cycles (sigma_v), %.3f / %.3f cycles (strain)\n", kLow, kHigh,
              sigma_low, sigma_high, strain_low, strain_high);
  EXPECT_LT(sigma_high, sigma_low);
  EXPECT_LT(strain_high, strain_low);
}

TEST_F(StressControl, TheTriangleWaveformPeaksAtAQuarterCycle) {
  World world = specimen_->world;
  ShearParams p = cycles_of(0.2, 1);
  p.waveform = ShearParams::Waveform::kTriangle;
  const ShearTest test(world, p);
  const double a = 0.2 * 98066.5;
  EXPECT_DOUBLE_EQ(test.tau_target(0.125), a);  // a quarter of the 0.5 s period
  EXPECT_DOUBLE_EQ(test.tau_target(0.375), -a);
  EXPECT_NEAR(test.tau_target(0.0625), 0.5 * a, 1e-9 * a);
  EXPECT_EQ(test.tau_target(-0.01), 0.0);  // the take-up
}

}  // namespace
}  // namespace ovaldem::solver
