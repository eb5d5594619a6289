// SPDX-License-Identifier: MIT
// The rolling-resistance law (solver/rolling_law.hpp) against its closed
// forms: a spring up to the slider's limit mu_r Fn and the limit beyond it,
// elastic unloading on reversal, the energy split between spring, dashpot
// and slider, the spring's natural frequency R* sqrt(k_roll / I), the
// effective radius of two curvatures and an ellipse's radius of curvature
// against the parametric curve's, and the refusal of bad parameters.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/rolling_law.hpp"

namespace ovaldem::solver {
namespace {

RollingLaw law_of(double mu_r, double k_roll, double gamma_roll = 0.0) {
  return RollingLaw(RollingParams{mu_r, k_roll, gamma_roll});
}

// Rolling at a constant rate: the force is k_roll times the displacement
// while below mu_r Fn, then holds at mu_r Fn with the spring at the limit's
// displacement; rolling back unloads along the spring, k_roll v dt a step.
TEST(RollingLaw, SticksUpToTheLimitThenSlidesAtIt) {
  const double fn = 2.0, k = 1e5, v = 1e-3, dt = 1e-6;
  const RollingLaw law = law_of(0.1, k);
  const double limit = 0.1 * fn;  // reached after limit / (k v dt) = 2000 steps
  double spring = 0.0;
  for (int n = 1; n <= 3000; ++n) {
    const double f = rolling_force(law, fn, v, dt, spring);
    const double elastic = k * n * v * dt;
    if (elastic < limit * (1.0 - 1e-9)) {
      ASSERT_NEAR(f, elastic, 1e-12 * limit) << "step " << n;
      ASSERT_NEAR(spring, n * v * dt, 1e-15) << "step " << n;
    } else if (elastic > limit * (1.0 + 1e-9)) {
      ASSERT_EQ(f, limit) << "step " << n;
      ASSERT_NEAR(spring, limit / k, 1e-18) << "step " << n;
    }
  }
  for (int n = 1; n <= 10; ++n) {
    const double f = rolling_force(law, fn, -v, dt, spring);
    EXPECT_NEAR(f, limit - k * n * v * dt, 1e-12 * limit) << "unloading step " << n;
  }
}

// Over a path that loads, slides, reverses and slides back, with the
// dashpot on: the work F v dt done on the contact goes to the spring, the
// dashpot and the slider (rolling_losses), but for k (dxi)^2 / 2 a step,
// dxi the step's change of the spring: the spring's energy is taken at the
// steps' ends and its force at the end of each (the world's balance takes
// the kinetic energy at the half steps for that, energy.hpp).
TEST(RollingLaw, WorkGoesToTheSpringTheDashpotAndTheSlider) {
  const double fn = 1.5, k = 2e5, gamma = 3.0, dt = 2e-6;
  const RollingLaw law = law_of(0.05, k, gamma);
  double spring = 0.0, work = 0.0, lost = 0.0, slid = 0.0, damped = 0.0, half_steps = 0.0;
  for (int n = 0; n < 20000; ++n) {
    const double v = 2e-3 * std::sin(2.0 * std::numbers::pi * n / 8000.0);
    const double before = spring;
    const double f = rolling_force(law, fn, v, dt, spring);
    const RollingLosses l = rolling_losses(law, v, dt, f, before, spring);
    work += f * v * dt;
    lost += l.total();
    slid += l.sliding;
    damped += l.damping;
    half_steps += 0.5 * k * (spring - before) * (spring - before);
  }
  ASSERT_GT(slid, 0.1 * work);     // the path slid
  ASSERT_GT(damped, 1e-3 * work);  // and the dashpot worked
  EXPECT_NEAR(work - rolling_energy(law, spring) - lost, half_steps, 1e-9 * work);
}

// A disk of radius R turning against a fixed body (a plate: R* = R) on the
// rolling spring alone: I theta'' = -k_roll R*^2 theta, so it rings at
// omega_n = R* sqrt(k_roll / I). Leapfrog's period error at omega_n dt =
// 0.01 is (omega_n dt)^2 / 24, far below the 1e-4 asked.
TEST(RollingLaw, SpringRingsAtItsNaturalFrequency) {
  const double r = 1.5e-3, mass = 2650.0 * std::numbers::pi * r * r, inertia = 0.5 * mass * r * r;
  const double k = 4e4;
  const double omega_n = r * std::sqrt(k / inertia), dt = 0.01 / omega_n;
  const RollingLaw law = law_of(10.0, k);  // never slides
  double spring = 0.0, omega = 1.0;
  std::vector<double> crossings;  // where omega changes sign downwards [s]
  for (long n = 0; crossings.size() < 6; ++n) {
    const double v_r = r * (0.0 - omega);
    const double f = rolling_force(law, 1.0, v_r, dt, spring);
    const double next = omega + r * f * dt / inertia;
    if (omega > 0.0 && next <= 0.0) crossings.push_back((n + omega / (omega - next)) * dt);
    omega = next;
    ASSERT_LT(n, 100000);
  }
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(period, 2.0 * std::numbers::pi / omega_n, 1e-4 * period);
}

TEST(RollingLaw, EffectiveRadiusAndAnEllipsesCurvature) {
  EXPECT_DOUBLE_EQ(effective_radius(1.5e-3, 1.2e-3), 1.5e-3 * 1.2e-3 / 2.7e-3);
  const double a = 2e-3, b = 1e-3;
  EXPECT_DOUBLE_EQ(ellipse_curvature_radius(a, b, 0.0), b * b / a);
  EXPECT_NEAR(ellipse_curvature_radius(a, b, 0.5 * std::numbers::pi), a * a / b, 1e-15);
  EXPECT_DOUBLE_EQ(ellipse_curvature_radius(b, b, 0.7), b);
  // Against the parametric curve (a cos t, b sin t): curvature
  // a b / (a^2 sin^2 t + b^2 cos^2 t)^(3/2), normal at tan(phi) = (a / b) tan(t).
  for (double t : {0.1, 0.4, 0.9, 1.3}) {
    const double q = a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t);
    const double rho = q * std::sqrt(q) / (a * b);
    const double phi = std::atan2(a * std::sin(t), b * std::cos(t));
    EXPECT_NEAR(ellipse_curvature_radius(a, b, phi), rho, 1e-12 * rho) << "t = " << t;
  }
}

TEST(RollingLaw, RefusesBadParametersNamingTheKey) {
  auto refused = [](const RollingParams& p) -> std::string {
    try {
      (void)RollingLaw(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refused({-0.1, 1e5, 0.0}).find("rolling_friction"), std::string::npos);
  EXPECT_NE(refused({0.1, std::nan(""), 0.0}).find("rolling_stiffness"), std::string::npos);
  EXPECT_NE(refused({0.1, 1e5, -1.0}).find("rolling_damping"), std::string::npos);
  EXPECT_NE(refused({0.1, 0.0, 0.0}).find("needs a rolling spring"), std::string::npos);
  EXPECT_EQ(refused({0.0, 0.0, 0.0}), "");  // off
  EXPECT_FALSE(law_of(0.0, 0.0).on());
  EXPECT_TRUE(law_of(0.1, 1e5).on());
}

}  // namespace
}  // namespace ovaldem::solver
