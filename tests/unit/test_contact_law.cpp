// SPDX-License-Identifier: MIT
// Head-on impact of two disks against the analytic linear spring-dashpot
// solution, for both forms of the normal law:
//  - tension allowed: the textbook e = exp(-zeta pi / sqrt(1 - zeta^2)) and
//    a contact lasting pi / omega_d;
//  - no tension (the default): the contact ends when kn delta + eta_n
//    d(delta)/dt reaches 0, at omega_d t* = pi - atan(2 zeta sqrt(1-zeta^2) /
//    (1 - 2 zeta^2)) (Schwager & Poeschel, PRE 75, 051304, 2007), and e is
//    the closing speed then over the speed before.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "helpers.hpp"
#include "solver/contact_law.hpp"

namespace ovaldem::solver {
namespace {

struct Impact {
  double restitution, duration;
};

// Two 3 mm disks approaching head-on at relative speed v, simulated with a
// fine dt so that the duration is resolved to well under 0.1%.
Impact simulate_impact(bool no_tension, double v) {
  const double d = 3e-3, dt = 2e-9;
  WorldParams w = test::no_gravity(dt);
  w.contact.no_tension = no_tension;
  Particles p;
  p.add(0.040 - 0.5 * d - 1e-6, 0.05, 0.0, 0.5 * d, 0.5 * d, w.density, w.thickness);
  p.add(0.040 + 0.5 * d + 1e-6, 0.05, 0.0, 0.5 * d, 0.5 * d, w.density, w.thickness);
  p.vx[0] = 0.5 * v;
  p.vx[1] = -0.5 * v;
  World world(w, std::move(p));
  long loaded_steps = 0;
  bool was_loaded = false, done = false;
  for (long s = 0; s < 200000 && !done; ++s) {
    world.step({.net_forces = true});
    const bool loaded = world.net_forces().fx[0] != 0.0;
    if (loaded) ++loaded_steps;
    if (was_loaded && !loaded) done = true;
    was_loaded = loaded;
  }
  EXPECT_TRUE(done) << "the impact did not end";
  const Particles& q = world.particles();
  return {(q.vx[1] - q.vx[0]) / v, static_cast<double>(loaded_steps) * dt};
}

struct Oscillator {
  double zeta, omega0, omega_d;
};

Oscillator pair_oscillator() {
  const ContactParams c;  // Table 1
  const double m_eff = 0.5 * test::disk_mass(3e-3);
  const double omega0 = std::sqrt(c.kn / m_eff);
  const double zeta = c.eta_n / (2.0 * std::sqrt(c.kn * m_eff));
  return {zeta, omega0, omega0 * std::sqrt(1.0 - zeta * zeta)};
}

TEST(ContactLaw, TextbookRestitutionAndDurationWithTensionAllowed) {
  const Oscillator o = pair_oscillator();
  const double e_exact = std::exp(-o.zeta * std::numbers::pi / std::sqrt(1.0 - o.zeta * o.zeta));
  const double t_exact = std::numbers::pi / o.omega_d;
  const Impact got = simulate_impact(false, 0.2);
  std::printf("tension allowed: zeta %.4f  e %.5f (analytic %.5f)  t_c %.4e s (analytic %.4e s)\n", o.zeta,
              got.restitution, e_exact, got.duration, t_exact);
  EXPECT_NEAR(got.restitution, e_exact, 0.01 * e_exact);
  EXPECT_NEAR(got.duration, t_exact, 0.01 * t_exact);
}

TEST(ContactLaw, ClampedRestitutionAndDurationWithoutTension) {
  const Oscillator o = pair_oscillator();
  const double z = o.zeta, s = std::sqrt(1.0 - z * z);
  const double phase = std::numbers::pi - std::atan(2.0 * z * s / (1.0 - 2.0 * z * z));
  const double t_end = phase / o.omega_d;
  // d(delta)/dt at t_end over the approach speed (delta(t) = v/omega_d e^{-z w0 t} sin(omega_d t)).
  const double e_exact = -std::exp(-z * o.omega0 * t_end) * (std::cos(phase) - z / s * std::sin(phase));
  const Impact got = simulate_impact(true, 0.2);
  std::printf("no tension:      zeta %.4f  e %.5f (analytic %.5f)  t_c %.4e s (analytic %.4e s)\n", z, got.restitution,
              e_exact, got.duration, t_end);
  EXPECT_NEAR(got.restitution, e_exact, 0.01 * e_exact);
  EXPECT_NEAR(got.duration, t_end, 0.01 * t_end);
  // The two laws differ by far more than the tolerance: the test tells them apart.
  EXPECT_GT(std::abs(t_end - std::numbers::pi / o.omega_d), 0.05 * t_end);
}

TEST(ContactLaw, SliderCapsTangentialForceAndResetsSpring) {
  ContactParams c;
  c.eta_t = 0.0;
  const ContactLaw law(c);
  double spring = 0.0;
  const double overlap = 1e-6, dt = 1e-6;
  // A slip of 1e-9 m per step: the spring loads linearly while it sticks...
  ContactForce f = contact_force(law, overlap, 0.0, 1e-3, dt, spring);
  EXPECT_DOUBLE_EQ(f.normal, c.kn * overlap);
  EXPECT_DOUBLE_EQ(f.tangential, c.kt * 1e-9);
  // ...and sits on the Coulomb limit once it slides.
  for (int k = 0; k < 2000; ++k) f = contact_force(law, overlap, 0.0, 1e-3, dt, spring);
  EXPECT_NEAR(f.tangential, law.mu * f.normal, 1e-12 * f.normal);
  EXPECT_NEAR(spring * c.kt, f.tangential, 1e-12 * f.normal);
  // Reversing the slip unloads the spring from the limit, not from zero.
  f = contact_force(law, overlap, 0.0, -1e-3, dt, spring);
  EXPECT_NEAR(f.tangential, law.mu * f.normal - c.kt * 1e-9, 1e-9 * f.normal);
}

// What a contact dissipates in a step (contact_losses), on inputs worked by
// hand: a round law (kn 1e6, kt 5e5, eta_n 10, eta_t 2, mu 0.5), dt 1e-6.
//  - sticking: Fn = 1e6 * 1e-5 + 10 * 0.01 = 10.1 N, the trial Ft = 5e5 *
//    (3e-6 + 0.02 * 1e-6) + 2 * 0.02 = 1.55 N < 5.05 N; the normal dashpot
//    10 * 0.01^2 * 1e-6 = 1e-9 J, the tangential 2 * 0.02^2 * 1e-6 = 8e-10 J,
//    the slider nothing;
//  - sliding (slip 0.5 m/s, spring 1e-5 m): trial 5e5 * 1.05e-5 + 1 = 6.25 N
//    > 5.05 N, so Ft = 5.05 N and the spring keeps 1.01e-5 m; the
//    tangential dashpot nothing, the slider 5.05 * (1.05e-5 - 1.01e-5) =
//    2.02e-6 J;
//  - opening fast, the force clamped at 0: Fn would be 10 - 20 < 0, so the
//    normal loss is -kn delta rate dt = 1e6 * 1e-5 * 2 * 1e-6 = 2e-5 J.
TEST(ContactLaw, LossesOnHandWorkedInputs) {
  ContactParams c;
  c.kn = 1e6;
  c.kt = 5e5;
  c.eta_n = 10.0;
  c.eta_t = 2.0;
  c.friction_deg = std::atan(0.5) * 180.0 / std::numbers::pi;
  const ContactLaw law(c);
  const double dt = 1e-6;
  auto losses = [&](double overlap, double rate, double slip, double spring) {
    const double before = spring;
    const ContactForce f = contact_force(law, overlap, rate, slip, dt, spring);
    return std::pair{f, contact_losses(law, overlap, rate, slip, dt, f, before, spring)};
  };
  const auto [stick, stuck] = losses(1e-5, 0.01, 0.02, 3e-6);
  EXPECT_NEAR(stick.normal, 10.1, 1e-12);
  EXPECT_NEAR(stick.tangential, 1.55, 1e-12);
  EXPECT_NEAR(stuck.normal, 1e-9, 1e-21);
  EXPECT_NEAR(stuck.tangential, 8e-10, 1e-21);
  EXPECT_NEAR(stuck.sliding, 0.0, 1e-21);
  const auto [slide, slid] = losses(1e-5, 0.01, 0.5, 1e-5);
  EXPECT_NEAR(slide.tangential, 5.05, 1e-12);
  EXPECT_NEAR(slid.tangential, 0.0, 1e-18);
  EXPECT_NEAR(slid.sliding, 2.02e-6, 1e-18);
  const auto [open, opened] = losses(1e-5, -2.0, 0.0, 0.0);
  EXPECT_EQ(open.normal, 0.0);
  EXPECT_NEAR(opened.normal, 2e-5, 1e-17);
  EXPECT_EQ(opened.tangential, 0.0);
}

}  // namespace
}  // namespace ovaldem::solver
