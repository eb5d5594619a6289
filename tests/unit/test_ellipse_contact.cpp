// SPDX-License-Identifier: MIT
// Ellipse contact geometry (paper Fig. 4) against an independent reference,
// the disk limit, and the ellipse-line contact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ellipse_reference.hpp"
#include "solver/collide.hpp"
#include "solver/random.hpp"

namespace ovaldem::solver {
namespace {

EllipsePose pose_of(const test::Ellipse& e) {
  const double c = std::cos(e.theta), s = std::sin(e.theta);
  const double a2 = e.A * e.A, b2 = e.B * e.B;
  return {a2 * c * c + b2 * s * s, (a2 - b2) * c * s, a2 * s * s + b2 * c * c, c, s};
}

test::Ellipse random_ellipse(Random& rng, double flat_lo, double flat_hi) {
  const double d = rng.uniform(2.4e-3, 3.6e-3), f = rng.uniform(flat_lo, flat_hi);
  return {0.5 * d / std::sqrt(f), 0.5 * d * std::sqrt(f), rng.uniform(0.0, 2.0 * std::numbers::pi)};
}

// Distance along direction (ex, ey) at which the two ellipses touch, to
// place the samples around contact: bisection on the solver's own decision
// (only the sampling uses it; every sample is judged by the reference).
double touching_distance(const test::Ellipse& a, const test::Ellipse& b, double ex, double ey) {
  double lo = 0.0, hi = a.A + b.A;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    ContactWarmStart w{ex, ey};
    ContactGeometry g{};
    (collide_ellipse_ellipse(mid * ex, mid * ey, pose_of(a), pose_of(b), w, true, g) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Errors {
  int pairs = 0, contacts = 0, wrong_decisions = 0, excused = 0, overlap_failures = 0;
  double overlap_rel = 0.0, overlap_abs = 0.0, normal = 0.0;
};

constexpr double kEquivalentDiameter = 3e-3;

// Judge one call of the solver against the reference.
void check_pair(const test::Ellipse& a, const test::Ellipse& b, double dx, double dy, ContactWarmStart w, bool fresh,
                Errors& e) {
  const test::ReferenceContact ref = test::reference_contact(a, b, dx, dy);
  ContactGeometry g{};
  const bool hit = collide_ellipse_ellipse(dx, dy, pose_of(a), pose_of(b), w, fresh, g);
  ++e.pairs;
  if (std::abs(ref.signed_distance) < 1e-9 * kEquivalentDiameter) {
    ++e.excused;
    return;
  }
  if (hit != (ref.signed_distance < 0.0)) {
    ++e.wrong_decisions;
    return;
  }
  if (!hit) return;
  ++e.contacts;
  const double overlap = -ref.signed_distance;
  const double err = std::abs(g.overlap - overlap);
  e.overlap_abs = std::max(e.overlap_abs, err);
  if (overlap > 1e-12) e.overlap_rel = std::max(e.overlap_rel, err / overlap);
  if (err > std::max(0.01 * overlap, 1e-9)) ++e.overlap_failures;  // the tolerance
  e.normal = std::max(e.normal, std::abs(std::atan2(g.nx * ref.ny - g.ny * ref.nx, g.nx * ref.nx + g.ny * ref.ny)));
  EXPECT_TRUE(std::isfinite(g.overlap) && std::isfinite(g.ax) && std::isfinite(g.bx));
}

enum class Start {
  kFresh,     // a new pair: the line of centres
  kStale,     // a normal 1e-3 rad off and no reciprocals: the robust search
  kTracking,  // last step's full warm start (poses turned by 1e-5 rad since)
};

// Random pairs around contact: overlaps and gaps up to 5% of the smaller
// short semi-axis, one in five within 1e-6 d of tangency.
Errors random_pairs(int count, double flat_lo, double flat_hi, std::uint64_t seed, Start start) {
  Random rng(seed);
  Errors e;
  for (int k = 0; k < count; ++k) {
    const test::Ellipse a = random_ellipse(rng, flat_lo, flat_hi);
    const test::Ellipse b = random_ellipse(rng, flat_lo, flat_hi);
    const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double ex = std::cos(phi), ey = std::sin(phi);
    const double touch = touching_distance(a, b, ex, ey);
    const double b_min = std::min(a.B, b.B);
    const double offset =
        (k % 5 == 0) ? rng.uniform(-1e-6, 1e-6) * kEquivalentDiameter : rng.uniform(-0.05, 0.05) * b_min;
    const double dx = (touch + offset) * ex, dy = (touch + offset) * ey;
    if (start == Start::kFresh) {
      check_pair(a, b, dx, dy, {ex, ey}, true, e);
    } else if (start == Start::kStale) {
      const test::ReferenceContact ref = test::reference_contact(a, b, dx, dy);
      const double c = std::cos(1e-3), s = std::sin(1e-3);
      check_pair(a, b, dx, dy, {ref.nx * c - ref.ny * s, ref.nx * s + ref.ny * c}, false, e);
    } else {
      // Last step: both turned back by 1e-5 rad, centres 1e-9 m closer.
      test::Ellipse a0 = a, b0 = b;
      a0.theta -= 1e-5;
      b0.theta += 1e-5;
      const double back = 1.0 - 1e-9 / std::hypot(dx, dy);
      ContactWarmStart w{ex, ey};
      ContactGeometry g0{};
      const bool touching = collide_ellipse_ellipse(dx * back, dy * back, pose_of(a0), pose_of(b0), w, true, g0);
      check_pair(a, b, dx, dy, w, !touching, e);
    }
  }
  return e;
}

void report_and_check(const char* what, const Errors& e) {
  std::printf(
      "%s: %d pairs, %d in contact, %d within 1e-9 d of tangency; wrong decisions %d; "
      "max overlap error %.3e m (relative, for overlaps > 1e-12 m: %.3e); max normal error %.3e rad\n",
      what, e.pairs, e.contacts, e.excused, e.wrong_decisions, e.overlap_abs, e.overlap_rel, e.normal);
  EXPECT_EQ(e.wrong_decisions, 0);
  EXPECT_EQ(e.overlap_failures, 0);
  EXPECT_LT(e.normal, 1e-4);
  EXPECT_GT(e.contacts, e.pairs / 4);
}

TEST(EllipseContact, MatchesIndependentReferenceOnRandomPairs) {
  report_and_check("flatness 0.3-1.0, fresh   ", random_pairs(10000, 0.3, 1.0, 11, Start::kFresh));
}

TEST(EllipseContact, MatchesReferenceFromAStaleNormal) {
  report_and_check("flatness 0.3-1.0, stale   ", random_pairs(3000, 0.3, 1.0, 12, Start::kStale));
}

TEST(EllipseContact, MatchesReferenceWhenTracking) {
  report_and_check("flatness 0.3-1.0, tracking", random_pairs(3000, 0.3, 1.0, 14, Start::kTracking));
}

TEST(EllipseContact, MatchesReferenceForVeryFlatElements) {
  report_and_check("flatness 0.2-0.3, fresh   ", random_pairs(3000, 0.2, 0.3, 13, Start::kFresh));
}

TEST(EllipseContact, NearParallelLongAxesSideBySide) {
  // Long axes almost parallel (within 1e-6 rad), flat sides facing each
  // other, one slid along the other: the flat, nearly degenerate case of the
  // common-normal search. Also long axes in line, tip to tip.
  Random rng(5);
  Errors e;
  for (int k = 0; k < 2000; ++k) {
    const double base = rng.uniform(0.0, std::numbers::pi);
    const test::Ellipse a{2.12e-3, 1.06e-3, base};
    const test::Ellipse b{2.12e-3, 1.06e-3, base + rng.uniform(-1e-6, 1e-6)};
    const bool side_by_side = k % 2 == 0;
    const double slide = rng.uniform(-0.3e-3, 0.3e-3);
    const double sep = (side_by_side ? 2.0 * 1.06e-3 : 2.0 * 2.12e-3) * (1.0 - rng.uniform(-0.02, 0.02));
    const double c = std::cos(base), s = std::sin(base);
    const double along = side_by_side ? slide : sep, across = side_by_side ? sep : slide;
    const double dx = along * c - across * s, dy = along * s + across * c;
    check_pair(a, b, dx, dy, {dx / std::hypot(dx, dy), dy / std::hypot(dx, dy)}, true, e);
  }
  report_and_check("near-parallel             ", e);
}

TEST(EllipseContact, FlatnessOneReproducesDisks) {
  Random rng(3);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double ra = rng.uniform(1.2e-3, 1.8e-3), rb = rng.uniform(1.2e-3, 1.8e-3);
    const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double dist = (ra + rb) * (1.0 - rng.uniform(1e-3, 0.02));
    const double dx = dist * std::cos(phi), dy = dist * std::sin(phi);
    const test::Ellipse ea{ra, ra, rng.uniform(0.0, 6.0)}, eb{rb, rb, rng.uniform(0.0, 6.0)};
    ContactGeometry disk{}, oval{};
    ASSERT_TRUE(collide_disk_disk(dx, dy, ra, rb, disk));
    ContactWarmStart w{std::cos(phi + 0.3), std::sin(phi + 0.3)};
    ASSERT_TRUE(collide_ellipse_ellipse(dx, dy, pose_of(ea), pose_of(eb), w, true, oval));
    const double scale = ra + rb;
    for (double diff : {oval.overlap - disk.overlap, oval.nx - disk.nx, oval.ny - disk.ny, (oval.ax - disk.ax) / scale,
                        (oval.ay - disk.ay) / scale, (oval.bx - disk.bx) / scale, (oval.by - disk.by) / scale})
      worst = std::max(worst, std::abs(diff));
    worst = std::max(worst, std::abs(oval.overlap - disk.overlap) / disk.overlap);
  }
  std::printf("flatness 1 vs the disk closed form: max relative difference %.3e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(EllipseContact, LineContactUsesTheSupportPoint) {
  // Paper Fig. 4(a): an ellipse tilted by 30 deg touching a bottom line.
  const test::Ellipse e{2.12e-3, 1.06e-3, std::numbers::pi / 6.0};
  const EllipsePose pose = pose_of(e);
  // Lowest point from the parametric form (A cos t, B sin t) rotated by
  // theta: y(t) = A cos t sin(theta) + B sin t cos(theta) is least where
  // (cos t, sin t) is along -(A sin(theta), B cos(theta)).
  const double t = std::atan2(-e.B * pose.c, -e.A * pose.s);
  const double lowest_x = e.A * std::cos(t) * pose.c - e.B * std::sin(t) * pose.s;
  const double lowest = e.A * std::cos(t) * pose.s + e.B * std::sin(t) * pose.c;
  ContactGeometry g{};
  const double overlap = 1e-6;
  ASSERT_TRUE(collide_ellipse_line(pose.m12, pose.m22, lowest + overlap, -1, g));
  EXPECT_NEAR(g.overlap, overlap, 1e-12);
  EXPECT_NEAR(g.ax, lowest_x, 1e-15);  // the contact lies under the support point
  EXPECT_DOUBLE_EQ(g.ny, -1.0);
  EXPECT_FALSE(collide_ellipse_line(pose.m12, pose.m22, lowest - 1e-9, -1, g));
}

// The separating-axis test without square roots (detail::separates) agrees
// with the sign of the gap d.u - sqrt(qa) - sqrt(qb) on random pairs and
// directions around contact, wherever the gap is beyond rounding (1e-15 of
// the reach); at 20,000 samples both answers come up thousands of times.
TEST(EllipseContact, SeparatingTestWithoutRootsMatchesTheGap) {
  Random rng(2024);
  int apart = 0, not_apart = 0;
  for (int n = 0; n < 20000; ++n) {
    const test::Ellipse a = random_ellipse(rng, 0.3, 1.0), b = random_ellipse(rng, 0.3, 1.0);
    const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi), psi = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double reach = a.A + b.A, dist = rng.uniform(0.3, 1.2) * reach;
    const double dx = dist * std::cos(phi), dy = dist * std::sin(phi);
    const double ux = std::cos(psi), uy = std::sin(psi);
    const double gap = detail::gap(dx, dy, pose_of(a), pose_of(b), ux, uy);
    if (std::abs(gap) < 1e-15 * reach) continue;
    const double expected = gap > 0.0 ? 1.0 : 0.0;
    ASSERT_EQ(detail::separates(dx, dy, pose_of(a), pose_of(b), ux, uy), expected) << "sample " << n << ", gap " << gap;
    (gap > 0.0 ? apart : not_apart) += 1;
  }
  std::printf("apart %d, not apart %d\n", apart, not_apart);
  EXPECT_GT(apart, 1000);
  EXPECT_GT(not_apart, 1000);
}

}  // namespace
}  // namespace ovaldem::solver
