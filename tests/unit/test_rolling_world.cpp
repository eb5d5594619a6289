// SPDX-License-Identifier: MIT
// The rolling resistance in the world (solver/rolling_law.hpp, issue 51),
// against closed forms: a disk on a plate with its slider off (no
// tangential friction, so only the rolling resistance turns it) rings at
// the rolling spring's natural frequency below the limit, decays with the
// dashpot's logarithmic decrement, and above the limit spins down against
// the constant torque mu_r R Fn, its kinetic energy going to the rolling
// slider; an oval's effective radius is the radius of curvature where it
// touches, between two ovals and against a plate; sheared disks with
// rolling resistance keep the energy balance; the springs survive a state
// file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "helpers.hpp"
#include "solver/contact_network.hpp"
#include "solver/shear_test.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::solver {
namespace {

constexpr double kGravity = 9.81;
constexpr double kR = 1.5e-3;  // the disk's radius [m]

RollingParams rolling(double mu_r, double damping = 0.0) {
  // Ai et al.'s spring for their model C (run/case_file.cpp's default).
  return {mu_r, 2.25 * ContactParams{}.kn * mu_r * mu_r, damping};
}

// A disk resting on the bottom plate at its static overlap m g / kn, its
// plate contact without a Coulomb slider, spinning at omega0.
World spinning_disk(const RollingParams& r, double omega0) {
  WorldParams w;
  w.wall.friction_deg = 0.0;
  w.wall.rolling = r;
  Particles p;
  p.add(0.04, kR, 0.0, kR, kR, w.density, w.thickness);
  p.y[0] = kR - p.mass[0] * kGravity / w.wall.kn;
  p.omega[0] = omega0;
  World world(w, std::move(p));
  world.bottom().active = true;
  return world;
}

TEST(RollingWorld, DiskBelowTheLimitRingsAtTheRollingSpringsFrequency) {
  const RollingParams r = rolling(0.1);
  const double omega0 = 0.05;  // rad/s: the spring's torque peaks at half the limit
  World world = spinning_disk(r, omega0);
  const double I = world.particles().inertia[0];
  EXPECT_NEAR(I, 0.5 * world.particles().mass[0] * kR * kR, 1e-12 * I);  // a disk's
  const double k_r = r.stiffness * kR * kR;                              // N m/rad (R* = R against a plate)
  const double omega_n = std::sqrt(k_r / I);
  const double limit = r.friction * kR * world.particles().mass[0] * kGravity;
  ASSERT_LT(std::sqrt(k_r * I) * omega0, 0.6 * limit);
  // Zero crossings of omega from + to -, over about 40 periods.
  const double dt = world.params().dt, theta0 = world.particles().theta[0];
  double first = -1.0, last = -1.0, was = omega0, low = theta0, high = theta0;
  int crossings = 0;
  for (int step = 0; step < 10000; ++step) {
    world.step();
    const double w = world.particles().omega[0];
    if (was > 0.0 && w <= 0.0) {
      const double t = world.time() - dt * w / (w - was);  // (linear between the two steps)
      if (first < 0.0) first = t;
      last = t;
      ++crossings;
    }
    was = w;
    low = std::min(low, world.particles().theta[0]);
    high = std::max(high, world.particles().theta[0]);
  }
  const double period = (last - first) / (crossings - 1), expected = 2.0 * std::numbers::pi / omega_n;
  // (About the angle its spring is unloaded at, which an incremental spring
  // loaded before the step's turn puts omega0 dt from theta0.)
  const double reach = 0.5 * (high - low);
  std::printf(
      "period %.6e s over %d periods, 2 pi sqrt(I / (k_roll R^2)) %.6e s; half its swing %.4e rad, "
      "omega0 / omega_n %.4e rad\n",
      period, crossings - 1, expected, reach, omega0 / omega_n);
  EXPECT_GE(crossings, 30);
  EXPECT_NEAR(period, expected, 2e-3 * expected);
  // It stays put: turns back and forth no farther than the spring lets it.
  EXPECT_NEAR(reach, omega0 / omega_n, 2e-3 * omega0 / omega_n);
  EXPECT_NEAR(world.particles().x[0], 0.04, 1e-15);
}

TEST(RollingWorld, TheRollingDashpotDecaysTheRingingAsAViscousOscillator) {
  const RollingParams undamped = rolling(0.1);
  World probe = spinning_disk(undamped, 0.05);
  const double I = probe.particles().inertia[0];
  const double k_r = undamped.stiffness * kR * kR;
  // A damping ratio of 2%: zeta = gamma R^2 / (2 sqrt(k_r I)).
  const double zeta = 0.02;
  const double gamma = zeta * 2.0 * std::sqrt(k_r * I) / (kR * kR);
  World world = spinning_disk(rolling(0.1, gamma), 0.05);
  // Successive positive peaks of omega, their ratio exp(-2 pi zeta / sqrt(1 - zeta^2)).
  std::vector<double> peaks;
  double before = 0.0, was = world.particles().omega[0];
  for (int step = 0; step < 6000; ++step) {
    world.step();
    const double w = world.particles().omega[0];
    if (was > before && was >= w && was > 0.0 && step > 1) peaks.push_back(was);
    before = was;
    was = w;
  }
  ASSERT_GE(peaks.size(), 10u);
  const double decrement = std::log(peaks[1] / peaks[9]) / 8.0;
  const double expected = 2.0 * std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta);
  std::printf("logarithmic decrement %.5f per period, 2 pi zeta / sqrt(1 - zeta^2) %.5f\n", decrement, expected);
  EXPECT_NEAR(decrement, expected, 0.02 * expected);
}

TEST(RollingWorld, DiskAboveTheLimitSpinsDownAgainstMuRRFnAndTheSliderTakesItsEnergy) {
  const RollingParams r = rolling(0.1);
  const double omega0 = 10.0;
  World world = spinning_disk(r, omega0);
  const Particles& p = world.particles();
  const double I = p.inertia[0];
  const double torque = r.friction * kR * p.mass[0] * kGravity;  // mu_r R* Fn
  const double alpha = torque / I;                               // the spin-down rate
  const double kinetic0 = 0.5 * I * omega0 * omega0;
  // omega against time while it slides: a straight line of slope -alpha.
  double st = 0.0, sw = 0.0, stt = 0.0, stw = 0.0;
  int n = 0;
  const double stop = omega0 / alpha;
  while (world.time() < 1.5 * stop) {
    const bool last = world.time() + world.params().dt >= 1.5 * stop;
    world.step({.energy = last});
    const double t = world.time();
    if (t > 0.1 * stop && t < 0.9 * stop) {
      st += t;
      sw += p.omega[0];
      stt += t * t;
      stw += t * p.omega[0];
      ++n;
    }
  }
  const double slope = (n * stw - st * sw) / (n * stt - st * st);
  const EnergyLedger& ledger = world.ledger();
  const EnergyState& now = world.energy();
  std::printf(
      "spin-down %.6e rad/s^2, mu_r R Fn / I %.6e; of %.6e J: rolling slider %.6e J, dashpot %.3e J, "
      "left %.3e J kinetic and %.3e J in the rolling spring\n",
      -slope, alpha, kinetic0, ledger.dissipated.rolling, ledger.dissipated.normal, now.kinetic, now.rolling);
  EXPECT_NEAR(-slope, alpha, 1e-3 * alpha);
  EXPECT_LT(std::abs(p.omega[0]), 0.01 * omega0);  // it has stopped (and rings below the limit)
  const double rotational = 0.5 * I * p.omega[0] * p.omega[0];
  EXPECT_NEAR(ledger.dissipated.rolling + rotational + now.rolling, kinetic0, 2e-3 * kinetic0);
  EXPECT_GT(ledger.dissipated.rolling, 0.99 * kinetic0);
  EXPECT_EQ(ledger.dissipated.sliding, 0.0);  // the tangential slider is off
}

// Two ovals on the x axis, axes along x and y, so that the common normal is
// x and each touches at the end of an axis: R* follows from b^2 / a and
// a^2 / b alone. Turning at rates whose difference stays below the limit,
// the first step's rolling force is k_roll R* dw dt + gamma R* dw, and its
// torque R* times that.
struct OvalPair {
  double a_i, b_i, theta_i, a_j, b_j, theta_j;
};

double first_step_rolling_torque(const OvalPair& o, const RollingParams& r, double dw, double* fn) {
  WorldParams w;
  w.gravity_y = 0.0;
  w.contact.rolling = r;
  Particles p;
  const double reach_i = o.theta_i == 0.0 ? o.a_i : o.b_i, reach_j = o.theta_j == 0.0 ? o.a_j : o.b_j;
  const double overlap = 2e-6;
  p.add(0.03, 0.02, o.theta_i, o.a_i, o.b_i, w.density, w.thickness);
  p.add(0.03 + reach_i + reach_j - overlap, 0.02, o.theta_j, o.a_j, o.b_j, w.density, w.thickness);
  p.omega[1] = dw;
  World world(w, std::move(p));
  const ContactNetwork net = contact_network(world);
  EXPECT_EQ(net.contacts.size(), 1u);
  const Contact& c = net.contacts.at(0);
  EXPECT_NEAR(c.nx, 1.0, 1e-12);
  EXPECT_NEAR(c.overlap, overlap, 1e-9);
  *fn = c.fn;
  return c.rolling_torque;
}

TEST(RollingWorld, AnOvalsEffectiveRadiusIsItsRadiusOfCurvatureWhereItTouches) {
  const RollingParams r = rolling(0.3, 1e-3);
  const double dw = 0.2, dt = WorldParams{}.dt;
  const OvalPair cases[] = {{2.0e-3, 1.0e-3, 0.0, 1.8e-3, 1.2e-3, std::numbers::pi / 2},
                            {2.0e-3, 1.0e-3, std::numbers::pi / 2, 1.8e-3, 1.2e-3, 0.0},
                            {1.5e-3, 1.5e-3, 0.0, 1.8e-3, 1.2e-3, 0.0}};
  for (const OvalPair& o : cases) {
    // The radius of curvature at the end of the long axis is b^2 / a, at the end of the short axis a^2 / b.
    const double rho_i = o.theta_i == 0.0 ? o.b_i * o.b_i / o.a_i : o.a_i * o.a_i / o.b_i;
    const double rho_j = o.theta_j == 0.0 ? o.b_j * o.b_j / o.a_j : o.a_j * o.a_j / o.b_j;
    const double r_eff = rho_i * rho_j / (rho_i + rho_j);
    double fn = 0.0;
    const double torque = first_step_rolling_torque(o, r, dw, &fn);
    const double expected = r_eff * (r.stiffness * r_eff * dw * dt + r.damping * r_eff * dw);
    std::printf("R* %.6e m: rolling torque %.6e N m, R* (k_roll R* dw dt + gamma R* dw) %.6e N m (limit %.3e)\n", r_eff,
                torque, expected, r.friction * r_eff * fn);
    ASSERT_LT(std::abs(expected), r.friction * r_eff * fn);
    EXPECT_NEAR(torque, expected, 1e-9 * std::abs(expected));
  }
}

TEST(RollingWorld, AnOvalOnAPlateRollsOnItsRadiusOfCurvature) {
  const RollingParams r = rolling(0.3);
  const double a = 2.0e-3, b = 1.0e-3, omega = -0.5, dt = WorldParams{}.dt;
  for (const double theta : {0.0, std::numbers::pi / 2}) {
    WorldParams w;
    w.wall.rolling = r;
    w.wall.friction_deg = 0.0;
    Particles p;
    const double half_height = theta == 0.0 ? b : a;
    p.add(0.04, half_height - 1e-6, theta, a, b, w.density, w.thickness);
    p.omega[0] = omega;
    World world(w, std::move(p));
    world.bottom().active = true;
    const ContactNetwork net = contact_network(world);
    ASSERT_EQ(net.contacts.size(), 1u);
    const double rho = theta == 0.0 ? a * a / b : b * b / a;  // lying flat: the short axis' end
    // The plate does not turn: the element rolls at R* (0 - omega).
    const double expected = rho * r.stiffness * rho * (-omega) * dt;
    std::printf("theta %.3f: rolling torque %.6e N m, rho^2 k_roll (-omega) dt %.6e N m\n", theta,
                net.contacts[0].rolling_torque, expected);
    EXPECT_NEAR(net.contacts[0].rolling_torque, expected, 1e-9 * expected);
  }
}

// A small dense bed of disks sheared with rolling resistance between
// elements and at the plates.
World rolling_bed(double mu_r) {
  World world = test::small_dense_specimen(200, 1.0).world;
  ContactParams contact = world.params().contact, wall = world.params().wall;
  contact.rolling = wall.rolling = rolling(mu_r, 1e-4);
  world.set_contact(contact);
  world.set_wall(wall);
  return world;
}

TEST(RollingWorld, ShearedDisksWithRollingResistanceKeepTheEnergyBalance) {
  World world = rolling_bed(0.2);
  ShearParams s;
  s.strain_rate = 2.0;
  ShearTest test(world, s);
  for (int step = 0; step <= 6000; ++step) test.step(step % 200 == 0);
  const ShearSample& last = test.sample();
  std::printf("gamma %.4f: balance error %.2e; rolling: dissipated %.4e J (sliding %.4e J), stored %.4e J of %.4e J\n",
              last.gamma, last.energy_balance_error, last.dissipated_rolling, last.dissipated_sliding,
              last.rolling_energy, last.elastic_energy);
  EXPECT_LT(std::abs(last.energy_balance_error), 0.01);
  EXPECT_GT(last.dissipated_rolling, 0.0);
  EXPECT_GT(last.rolling_energy, 0.0);
  EXPECT_LT(last.rolling_energy, last.elastic_energy);
}

TEST(RollingWorld, RollingSpringsSurviveAStateFile) {
  World world = rolling_bed(0.2);
  ShearTest test(world, ShearParams{});
  for (int step = 0; step < 800; ++step) test.step();
  int loaded = 0;
  for (double spring : world.neighbors().pairs().rolling) loaded += spring != 0.0;
  ASSERT_GT(loaded, 50);
  const std::string path = (std::filesystem::temp_directory_path() / "ovaldem_rolling.state").string();
  save_state(path, world, &test);
  SavedState back = load_state(path);
  EXPECT_EQ(back.world.neighbors().pairs().rolling, world.neighbors().pairs().rolling);
  EXPECT_EQ(back.world.bottom().rolling, world.bottom().rolling);
  EXPECT_EQ(back.world.params().contact.rolling.friction, 0.2);
  ShearTest again(back.world, *back.shear);
  for (int step = 0; step < 500; ++step) {
    test.step(step == 499);
    again.step(step == 499);
  }
  std::filesystem::remove(path);
  EXPECT_EQ(back.world.particles().omega, world.particles().omega);
  EXPECT_EQ(again.sample().dissipated_rolling, test.sample().dissipated_rolling);
}

TEST(RollingWorld, ALawThatStopsResistingRollingDropsItsSprings) {
  World world = rolling_bed(0.2);
  ShearTest test(world, ShearParams{});
  for (int step = 0; step < 200; ++step) test.step();
  ASSERT_EQ(world.neighbors().pairs().rolling.size(), world.neighbors().pairs().size());
  ContactParams off = world.params().contact;
  off.rolling = {};
  world.set_contact(off);
  EXPECT_TRUE(world.neighbors().pairs().rolling.empty());
  EXPECT_TRUE(world.resists_rolling());  // the plates still do
  ContactParams wall = world.params().wall;
  wall.rolling = {};
  world.set_wall(wall);
  EXPECT_FALSE(world.resists_rolling());
  EXPECT_TRUE(world.bottom().rolling.empty());
}

}  // namespace
}  // namespace ovaldem::solver
