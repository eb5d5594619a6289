// Stress-controlled cyclic simple shear at constant volume (loading
// cyclic-stress): the servo makes tau on the top boundary follow its target,
// the height stays put, and a larger cyclic stress ratio liquefies a loose
// specimen in fewer cycles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"
#include "helpers.hpp"

namespace ovaldem {
namespace {

// 200 disks, loosely deposited (the material's 27 deg), at 1 kgf/cm2.
class StressControl : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PreparationParams p;
    p.assembly.count = 200;
    p.deposition_friction_deg = 27.0;
    p.sigma_v0 = 98066.5;
    specimen_ = &test::cached_specimen(p);
  }
  static ShearParams cycles_of(double csr, int cycles) {
    ShearParams s;
    s.loading = ShearParams::Loading::CyclicStress;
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
  std::printf("first cycle of csr %.2f at 2 Hz: |tau - target| at most %.2f%% of the amplitude, rms %.2f%%\n",
              kCsr, 100.0 * worst / amplitude, 100.0 * std::sqrt(sum2 / n) / amplitude);
  EXPECT_LT(worst, 0.05 * amplitude);
  EXPECT_NEAR(test.cycles_done(), 1.0, 1e-6);
}

TEST_F(StressControl, ALargerCyclicStressRatioLiquefiesSooner) {
  double n_at[2][2];
  const double csr[2] = {0.25, 0.35};
  for (int k = 0; k < 2; ++k) {
    World world = specimen_->world;
    ShearTest test(world, cycles_of(csr[k], 20));
    while (!test.done()) test.step();
    n_at[k][0] = test.state().liquefied_sigma_at;
    n_at[k][1] = test.state().liquefied_strain_at;
    std::printf("csr %.2f: N_L %.3f cycles (sigma_v <= 5%%), %.3f cycles (7.5%% double amplitude)\n", csr[k],
                n_at[k][0], n_at[k][1]);
    ASSERT_GT(n_at[k][0], 0.0) << "csr " << csr[k] << " did not liquefy by sigma_v in 20 cycles";
    ASSERT_GT(n_at[k][1], 0.0) << "csr " << csr[k] << " did not reach 7.5% double amplitude in 20 cycles";
  }
  EXPECT_LT(n_at[1][0], n_at[0][0]);
  EXPECT_LT(n_at[1][1], n_at[0][1]);
}

TEST_F(StressControl, TheTriangleWaveformPeaksAtAQuarterCycle) {
  World world = specimen_->world;
  ShearParams p = cycles_of(0.2, 1);
  p.waveform = ShearParams::Waveform::Triangle;
  const ShearTest test(world, p);
  const double a = 0.2 * 98066.5;
  EXPECT_DOUBLE_EQ(test.tau_target(0.125), a);      // a quarter of the 0.5 s period
  EXPECT_DOUBLE_EQ(test.tau_target(0.375), -a);
  EXPECT_NEAR(test.tau_target(0.0625), 0.5 * a, 1e-9 * a);
  EXPECT_EQ(test.tau_target(-0.01), 0.0);           // the take-up
}

}  // namespace
}  // namespace ovaldem
