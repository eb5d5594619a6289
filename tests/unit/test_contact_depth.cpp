// SPDX-License-Identifier: MIT
// The contact geometry at every depth the guard admits, against an
// independent computation that shares no code with the solver: for convex
// bodies the penetration depth along the common normal is
//     delta = min over unit n of  h_a(n) + h_b(-n) - (c_b - c_a).n,
// h the support function. Here h of an ellipse with semi-axes A, B turned by
// theta is sqrt(A^2 cos^2(phi - theta) + B^2 sin^2(phi - theta)) for the
// direction at angle phi, in long double; the minimum over phi is found by
// a scan and bisection on the analytic derivative. The minimiser is the
// normal; the contact point is midway between the support points (the
// point of each boundary whose outward normal is n, resp. -n); the depth at
// which the geometry fails is min(rho_a + rho_b, h_a + h_b) there, rho an
// ellipse's radius of curvature A^2 B^2 / h^3 (collide.hpp).
//
// Pairs: flatness 1.0 to 0.3, random orientations and directions, overlaps
// log-uniform from 1e-9 m up to the deepest the guard admits (half the
// depth limit, WorldParams::max_overlap_ratio). Each pair goes through the
// solver fresh (the full common-normal search), tracked (one Newton step
// from a warm start of a pose 1e-7 rad and 2e-9 m away) and, for disks,
// the closed form. The tolerances sit well below 1e-6: the test checks on
// every pair that an answer perturbed by 1e-6 (relative overlap, normal
// angle) fails them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solver/collide.hpp"
#include "solver/random.hpp"
#include "solver/world.hpp"

namespace ovaldem::solver {
namespace {

using Real = long double;

struct Shape {
  double A, B, theta;  // semi-axes A >= B [m], long axis angle [rad]
};

// h(phi) and dh/dphi of one ellipse.
Real support(const Shape& e, Real phi) {
  const Real c = std::cos(phi - e.theta), s = std::sin(phi - e.theta);
  return std::sqrt(Real(e.A) * e.A * c * c + Real(e.B) * e.B * s * s);
}
Real support_slope(const Shape& e, Real phi) {
  const Real c = std::cos(phi - e.theta), s = std::sin(phi - e.theta);
  return (Real(e.B) * e.B - Real(e.A) * e.A) * c * s / support(e, phi);
}

struct Reference {
  Real overlap;      // > 0: overlapping [m]
  Real phi;          // the normal's angle, a -> b
  Real px, py;       // the contact point relative to a's centre [m]
  Real depth_limit;  // [m]
  int minima;        // local minima of the scan (1: the normal is unique)
};

// f(phi) = h_a + h_b - d.n and its derivative.
Real depth_function(const Shape& a, const Shape& b, Real dx, Real dy, Real phi) {
  return support(a, phi) + support(b, phi) - (dx * std::cos(phi) + dy * std::sin(phi));
}
Real depth_slope(const Shape& a, const Shape& b, Real dx, Real dy, Real phi) {
  return support_slope(a, phi) + support_slope(b, phi) + dx * std::sin(phi) - dy * std::cos(phi);
}

// The support point of an ellipse (relative to its centre) whose outward
// normal is at angle phi: the parametric point (A cos t, B sin t) turned by
// theta, with (cos t, sin t) along (A cos psi, B sin psi), psi = phi - theta.
void support_point(const Shape& e, Real phi, Real& x, Real& y) {
  const Real psi = phi - e.theta;
  const Real t = std::atan2(Real(e.B) * std::sin(psi), Real(e.A) * std::cos(psi));
  const Real u = e.A * std::cos(t), v = e.B * std::sin(t);
  x = u * std::cos(Real(e.theta)) - v * std::sin(Real(e.theta));
  y = u * std::sin(Real(e.theta)) + v * std::cos(Real(e.theta));
}

// `scan` samples of phi find the global minimum's bracket (and count the
// local minima); bisection on f' = 0 in it finishes.
Reference reference(const Shape& a, const Shape& b, Real dx, Real dy, int scan = 180) {
  const Real two_pi = 2 * std::numbers::pi_v<Real>, h = two_pi / scan;
  std::vector<Real> f(static_cast<std::size_t>(scan));
  for (int k = 0; k < scan; ++k) f[static_cast<std::size_t>(k)] = depth_function(a, b, dx, dy, k * h);
  int best = 0, minima = 0;
  auto at = [&](int k) { return f[static_cast<std::size_t>((k + scan) % scan)]; };
  for (int k = 0; k < scan; ++k) {
    if (at(k) < at(best)) best = k;
    if (at(k) < at(k - 1) && at(k) <= at(k + 1)) ++minima;
  }
  Real lo = (best - 1) * h, hi = (best + 1) * h;
  for (int it = 0; it < 80; ++it) {
    const Real mid = 0.5L * (lo + hi);
    (depth_slope(a, b, dx, dy, mid) < 0 ? lo : hi) = mid;
  }
  Reference r;
  r.phi = 0.5L * (lo + hi);
  r.overlap = depth_function(a, b, dx, dy, r.phi);
  r.minima = minima;
  Real ax, ay, bx, by;
  support_point(a, r.phi, ax, ay);
  support_point(b, r.phi + std::numbers::pi_v<Real>, bx, by);
  r.px = 0.5L * (ax + dx + bx);
  r.py = 0.5L * (ay + dy + by);
  const Real ha = support(a, r.phi), hb = support(b, r.phi);
  const Real rho_a = Real(a.A) * a.A * a.B * a.B / (ha * ha * ha);
  const Real rho_b = Real(b.A) * b.A * b.B * b.B / (hb * hb * hb);
  r.depth_limit = std::min(rho_a + rho_b, ha + hb);
  return r;
}

EllipsePose pose_of(const Shape& e) {
  const double c = std::cos(e.theta), s = std::sin(e.theta);
  const ShapeMatrix m = shape_matrix(e.A * e.A, e.B * e.B, c, s);
  return {m.m11, m.m12, m.m22, c, s};
}

Shape random_shape(Random& rng, double flatness) {
  const double d = rng.uniform(2.4e-3, 3.6e-3);
  return {0.5 * d / std::sqrt(flatness), 0.5 * d * std::sqrt(flatness), rng.uniform(0.0, 2.0 * std::numbers::pi)};
}

// The centre distance along (ex, ey) at which the reference overlap is
// `target` (the overlap falls as the distance grows).
double distance_for_overlap(const Shape& a, const Shape& b, double ex, double ey, Real target) {
  double lo = 0.0, hi = a.A + b.A;
  for (int it = 0; it < 52; ++it) {
    const double mid = 0.5 * (lo + hi);
    (reference(a, b, mid * ex, mid * ey).overlap > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// How far an answer is from the reference.
struct Miss {
  double overlap_rel, normal_rad, point_m, depth_rel;
};
Miss miss(const ContactGeometry& g, const Reference& r) {
  const Real cn = std::cos(r.phi), sn = std::sin(r.phi);
  return {static_cast<double>(std::abs(g.overlap - r.overlap) / r.overlap),
          static_cast<double>(std::abs(std::atan2(g.ny * cn - g.nx * sn, g.nx * cn + g.ny * sn))),
          static_cast<double>(std::hypot(g.ax - r.px, g.ay - r.py)),
          static_cast<double>(std::abs(g.depth_limit - r.depth_limit) / r.depth_limit)};
}

// The tolerances. 1e-6 relative in overlap or normal must fail them.
constexpr double kOverlapTol = 1e-8;  // relative
constexpr double kNormalTol = 1e-10;  // rad
constexpr double kPointTol = 1e-13;   // m
constexpr double kDepthTol = 1e-4;    // relative: the limit is taken at the step's starting normal

struct Worst {
  int pairs = 0, failures = 0, multiple_minima = 0;
  Miss fresh{}, tracked{}, disk{};
  double deepest_ratio = 0.0;  // overlap over depth limit, the largest tried
  void add(Miss& w, const Miss& m) {
    w = {std::max(w.overlap_rel, m.overlap_rel), std::max(w.normal_rad, m.normal_rad), std::max(w.point_m, m.point_m),
         std::max(w.depth_rel, m.depth_rel)};
    if (m.overlap_rel > kOverlapTol || m.normal_rad > kNormalTol || m.point_m > kPointTol || m.depth_rel > kDepthTol)
      ++failures;
  }
};

// An answer 1e-6 off must fail the check: the reference and the
// tolerances tell the solver's answer from a perturbed one.
void expect_perturbation_caught(const ContactGeometry& g, const Reference& r) {
  ContactGeometry deeper = g;
  deeper.overlap *= 1.0 + 1e-6;
  EXPECT_GT(miss(deeper, r).overlap_rel, kOverlapTol);
  ContactGeometry turned = g;
  const double c = std::cos(1e-6), s = std::sin(1e-6);
  turned.nx = g.nx * c - g.ny * s;
  turned.ny = g.nx * s + g.ny * c;
  EXPECT_GT(miss(turned, r).normal_rad, kNormalTol);
}

Worst check_flatness(double flatness, int count, std::uint64_t seed) {
  Random rng(seed);
  Worst w;
  const double ratio = WorldParams{}.max_overlap_ratio;
  for (int k = 0; k < count; ++k) {
    const Shape a = random_shape(rng, flatness), b = random_shape(rng, flatness);
    const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi), ex = std::cos(phi), ey = std::sin(phi);
    // The deepest the guard admits along this direction, by bisection on
    // the reference's overlap over its depth limit (to 1e-9 of the
    // distance: the target depth is drawn below it).
    double lo = 0.0, hi = distance_for_overlap(a, b, ex, ey, 0.0L);
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Reference r = reference(a, b, mid * ex, mid * ey);
      (r.overlap > ratio * r.depth_limit ? lo : hi) = mid;
    }
    const Real deepest = reference(a, b, hi * ex, hi * ey).overlap;
    const Real target = k % 10 == 0 ? deepest  // every tenth at the guard's limit
                                    : std::exp(rng.uniform(std::log(1e-9), std::log(static_cast<double>(deepest))));
    const double dist = distance_for_overlap(a, b, ex, ey, target);
    const double dx = dist * ex, dy = dist * ey;
    const Reference r = reference(a, b, dx, dy, 4000);
    ++w.pairs;
    w.deepest_ratio = std::max(w.deepest_ratio, static_cast<double>(r.overlap / r.depth_limit));
    if (r.minima > 1) ++w.multiple_minima;

    ContactWarmStart fresh{ex, ey};
    ContactGeometry g{};
    EXPECT_TRUE(collide_ellipse_ellipse(dx, dy, pose_of(a), pose_of(b), fresh, true, g));
    w.add(w.fresh, miss(g, r));
    expect_perturbation_caught(g, r);

    // Tracked: last step's warm start, at a pose turned by 1e-7 rad and
    // 2e-9 m deeper (both in contact).
    Shape a0 = a, b0 = b;
    a0.theta -= 1e-7;
    b0.theta += 1e-7;
    const double back = 1.0 - 2e-9 / dist;
    ContactWarmStart warm{ex, ey};
    ContactGeometry g0{};
    EXPECT_TRUE(collide_ellipse_ellipse(dx * back, dy * back, pose_of(a0), pose_of(b0), warm, true, g0));
    ContactGeometry gt{};
    EXPECT_TRUE(collide_ellipse_ellipse(dx, dy, pose_of(a), pose_of(b), warm, false, gt));
    w.add(w.tracked, miss(gt, r));

    if (flatness == 1.0) {
      ContactGeometry gd{};
      EXPECT_TRUE(collide_disk_disk(dx, dy, a.A, b.A, gd));
      w.add(w.disk, miss(gd, r));
    }
  }
  return w;
}

void report(double flatness, const Worst& w) {
  std::printf(
      "flatness %.2f: %d pairs, overlap 1e-9 m to %.3f of the depth limit; worst fresh: overlap %.2e "
      "(relative), normal %.2e rad, point %.2e m, depth limit %.2e; tracked: %.2e, %.2e rad, %.2e m, %.2e",
      flatness, w.pairs, w.deepest_ratio, w.fresh.overlap_rel, w.fresh.normal_rad, w.fresh.point_m, w.fresh.depth_rel,
      w.tracked.overlap_rel, w.tracked.normal_rad, w.tracked.point_m, w.tracked.depth_rel);
  if (flatness == 1.0)
    std::printf("; disk closed form: %.2e, %.2e rad, %.2e m, %.2e", w.disk.overlap_rel, w.disk.normal_rad,
                w.disk.point_m, w.disk.depth_rel);
  std::printf("; pairs with more than one local minimum of the depth function: %d\n", w.multiple_minima);
  EXPECT_EQ(w.failures, 0);
  EXPECT_GT(w.deepest_ratio, 0.99 * WorldParams{}.max_overlap_ratio);  // the range reaches the guard's limit
}

class ContactDepth : public ::testing::TestWithParam<double> {};

TEST_P(ContactDepth, MatchesTheSupportFunctionMinimumUpToTheGuardsLimit) {
  const double flatness = GetParam();
  const Worst w = check_flatness(flatness, 100, 1000 + static_cast<std::uint64_t>(flatness * 100));
  report(flatness, w);
}

INSTANTIATE_TEST_SUITE_P(Flatness, ContactDepth, ::testing::Values(1.0, 0.8, 0.65, 0.5, 0.4, 0.3),
                         [](const auto& info) {
                           return "flatness_" + std::to_string(static_cast<int>(info.param * 100));
                         });

}  // namespace
}  // namespace ovaldem::solver
