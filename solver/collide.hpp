// SPDX-License-Identifier: MIT
#pragma once
// Contact geometry: pure functions of two shapes and their relative pose,
// returning a small struct. One function per shape pair, named in argument
// order. The contact law never sees shapes.

#include <algorithm>
#include <cmath>
#include <limits>

namespace ovaldem::solver {

struct ContactGeometry {
  double nx, ny;   // unit normal from the first body towards the second
  double overlap;  // penetration along the normal [m], > 0 in contact
  double ax, ay;   // contact point minus the first body's centre [m]
  double bx, by;   // contact point minus the second body's centre [m]
  // The overlap at which this contact's geometry stops being valid [m]
  // (the guard of world.hpp compares the overlap with it). For two convex
  // bodies it is the smaller of
  //  - rho_a + rho_b, the radii of curvature at the two support points:
  //    along the common normal the gap g(n) of collide_ellipse_ellipse has
  //    g'' = overlap - (rho_a + rho_b), so at that depth the normal stops
  //    being a strict optimum and turns freely with the pose;
  //  - s_a + s_b, the support half-widths along the normal: the centres lie
  //    d.n = s_a + s_b - overlap apart along it, so at that depth they pass
  //    each other and the normal flips.
  // For two disks both are ra + rb (the centres coincide); for a line, whose
  // radius of curvature is infinite, the ellipse's half-width along the
  // line's normal (its centre reaches the line). 0: the common-normal solve
  // did not converge, so the geometry is not known to be right at any depth.
  double depth_limit;
};

// Two disks of radii ra, rb; (dx, dy) = centre of b minus centre of a.
// Exact closed form. The contact point is the middle of the overlap.
inline bool collide_disk_disk(double dx, double dy, double ra, double rb, ContactGeometry& g) {
  const double reach = ra + rb;
  const double d2 = dx * dx + dy * dy;
  if (d2 >= reach * reach) return false;
  const double d = std::sqrt(d2);
  if (d > 0.0) {
    g.nx = dx / d;
    g.ny = dy / d;
  } else {  // coincident centres: any normal is as good as another
    g.nx = 1.0;
    g.ny = 0.0;
  }
  g.overlap = reach - d;
  g.depth_limit = reach;
  const double arm_a = ra - 0.5 * g.overlap;
  const double arm_b = rb - 0.5 * g.overlap;
  g.ax = arm_a * g.nx;
  g.ay = arm_a * g.ny;
  g.bx = -arm_b * g.nx;
  g.by = -arm_b * g.ny;
  return true;
}

// An ellipse (shape matrix M = R diag(a^2, b^2) R^T: m11, m12, m22) against a
// horizontal line at signed height `height` of the line above the centre,
// whose solid side is `side` = +1 (line above, solid above it: a top plate) or
// -1 (a bottom plate). Paper Fig. 4(a): the point of the ellipse whose normal
// is the line's normal is the support point in direction side*y, at height
// side*sqrt(m22) from the centre; compare that with the line's distance.
// A disk of radius r is the special case m11 = m22 = r^2, m12 = 0.
// (m11 is not needed: only the vertical half-width matters for a horizontal line.)
inline bool collide_ellipse_line(double m12, double m22, double height, int side, ContactGeometry& g) {
  const double half = std::sqrt(m22);           // support half-height
  const double overlap = half - side * height;  // side*height: centre-line gap
  if (overlap <= 0.0) return false;
  g.nx = 0.0;
  g.ny = side;
  g.overlap = overlap;
  // Support point of the ellipse in direction n: M n / sqrt(n^T M n).
  g.ax = side * m12 / half;
  g.ay = side * half - 0.5 * side * overlap;  // middle of the overlap
  g.bx = g.by = 0.0;                          // the line has no centre
  g.depth_limit = half;                       // the centre reaches the line
  return true;
}

// Orientation and shape matrix M = R diag(a^2, b^2) R^T of an ellipse with
// long axis along (c, s) = (cos theta, sin theta).
struct EllipsePose {
  double m11, m12, m22;
  double c, s;
};

// What a contact keeps from one step to the next to start the next search
// near its answer: the last normal (or separating axis) and the reciprocals
// 1/s_a, 1/s_b and 1/g'' there (0: unknown).
struct ContactWarmStart {
  double nx, ny;
  double inv_sa = 0.0, inv_sb = 0.0, inv_g2 = 0.0;
};

namespace detail {

// The gap g(u) of collide_ellipse_ellipse and its first two derivatives with
// respect to the angle phi of u = (cos phi, sin phi), t = du/dphi = perp(u).
// For each ellipse the support half-width s = sqrt(q), q = u^T M u, and with
// p = u^T M t and r = t^T M t = trace(M) - q:
//   s' = p / s,   s'' = (r - q - s'^2) / s.
// In the (u, t) frame the support point is s u + s' t, and it moves along t
// at the ellipse's radius of curvature there, rho = s + s''.
struct GapLocal {
  double g, g1, g2;
  double sa, sa1, rho_a, inv_sa;
  double sb, sb1, rho_b, inv_sb;
};

// The quadratic forms of both ellipses along u and t: q = u^T M u,
// p = u^T M t, r = t^T M t = trace(M) - q.
struct SupportForms {
  double qa, qb, pa, pb, ra, rb;
};
inline SupportForms support_forms(const EllipsePose& a, const EllipsePose& b, double ux, double uy) {
  const double xx = ux * ux, yy = uy * uy, xy = ux * uy, xmy = xx - yy;
  SupportForms f;
  f.qa = a.m11 * xx + 2.0 * a.m12 * xy + a.m22 * yy;
  f.qb = b.m11 * xx + 2.0 * b.m12 * xy + b.m22 * yy;
  f.pa = (a.m22 - a.m11) * xy + a.m12 * xmy;
  f.pb = (b.m22 - b.m11) * xy + b.m12 * xmy;
  f.ra = a.m11 + a.m22 - f.qa;
  f.rb = b.m11 + b.m22 - f.qb;
  return f;
}

// The gap and its derivatives from the forms and the reciprocal support
// half-widths inv_a = 1/sqrt(qa), inv_b = 1/sqrt(qb).
inline GapLocal gap_local(double dx, double dy, const SupportForms& f, double ux, double uy, double inv_a,
                          double inv_b) {
  GapLocal L;
  L.inv_sa = inv_a;
  L.inv_sb = inv_b;
  L.sa = f.qa * inv_a;
  L.sb = f.qb * inv_b;
  L.sa1 = f.pa * inv_a;
  L.sb1 = f.pb * inv_b;
  const double sa2 = (f.ra - f.qa - L.sa1 * L.sa1) * inv_a;
  const double sb2 = (f.rb - f.qb - L.sb1 * L.sb1) * inv_b;
  L.rho_a = L.sa + sa2;
  L.rho_b = L.sb + sb2;
  const double dn = dx * ux + dy * uy, dt = dy * ux - dx * uy;
  L.g = dn - L.sa - L.sb;
  L.g1 = dt - L.sa1 - L.sb1;
  L.g2 = -dn - sa2 - sb2;
  return L;
}

// Exactly, the reciprocals from square roots.
inline GapLocal gap_local(double dx, double dy, const EllipsePose& a, const EllipsePose& b, double ux, double uy) {
  const SupportForms f = support_forms(a, b, ux, uy);
  return gap_local(dx, dy, f, ux, uy, 1.0 / std::sqrt(f.qa), 1.0 / std::sqrt(f.qb));
}

// A tracked contact refines last step's reciprocals instead of taking roots
// and quotients: with e = 1 - q y^2 for y ~ 1/sqrt(q), and e = 1 - x z for
// z ~ 1/x, the series (1 - e)^(-1/2) = 1 + e/2 + 3e^2/8 and 1/(1 - e) =
// 1 + e + e^2 are exact to below 4e-16 while |e| < kNearLimit.
constexpr double kNearLimit = 1e-5;
inline double rsqrt_series(double y, double e) { return y * (1.0 + e * (0.5 + 0.375 * e)); }
inline double reciprocal_series(double z, double e) { return z * (1.0 + e * (1.0 + e)); }

inline double gap(double dx, double dy, const EllipsePose& a, const EllipsePose& b, double ux, double uy) {
  const double xx = ux * ux, yy = uy * uy, xy2 = 2.0 * ux * uy;
  return dx * ux + dy * uy - std::sqrt(a.m11 * xx + a.m12 * xy2 + a.m22 * yy) -
         std::sqrt(b.m11 * xx + b.m12 * xy2 + b.m22 * yy);
}

// Whether the direction u separates the two ellipses, gap(u) > 0, without
// square roots: d.u > sqrt(qa) + sqrt(qb) exactly when d.u > 0 and
// h = (d.u)^2 - qa - qb has h > 0 and h^2 > 4 qa qb. 1 or 0 (a number: the
// vectorised pass selects with it), from support_forms' terms, which that
// pass computes at the same u for the tracked step.
inline double separates(double dx, double dy, const EllipsePose& a, const EllipsePose& b, double ux, double uy) {
  const SupportForms f = support_forms(a, b, ux, uy);
  const double dn = dx * ux + dy * uy;
  const double h = dn * dn - f.qa - f.qb;
  return dn > 0.0 ? (h > 0.0 ? (h * h > 4.0 * f.qa * f.qb ? 1.0 : 0.0) : 0.0) : 0.0;
}

// Below this Newton step [rad] the iteration is in its quadratic regime: a
// tracked contact, whose normal has turned by about omega dt since the last
// step (1e-6 rad and less), finishes with one step; the gap is then its
// quadratic model's maximum, whose error is of the order g3 step^3 (g3 the
// gap's third derivative).
constexpr double kFinalStep = 1e-4;
// The full search iterates on until its step is below this [rad], so that
// the finishing step leaves the normal ~1e-14 rad and the overlap ~1e-25 m
// off (test ContactDepth.*; from a step of 1e-4 they were 1e-8 rad and
// 3e-16 m, 3e-7 of an overlap of 1e-9 m).
constexpr double kSearchStep = 1e-7;

// Finish from a point u where the Newton step `step` is small: rotate the
// normal by it, take the gap as the quadratic model's maximum g + g1 step/2,
// and move the support points A (of a, normal u) and A' (of b, normal -u)
// along t by their radii of curvature times the step. Contact point: midway
// between A and A'. Returns whether they touch; g is written either way (no
// branch, for the vectorised tracking) and means something only then.
// `converged`: false when the search stopped short of the optimum (its depth
// limit is then 0: ContactGeometry::depth_limit).
inline bool finish(double dx, double dy, const GapLocal& L, double ux, double uy, double step, double inv_g2,
                   ContactWarmStart& w, ContactGeometry& g, bool converged = true) {
  const double tx = -uy, ty = ux;
  const double c = 1.0 - 0.5 * step * step;  // cos(step) to O(step^4); sin(step) ~ step
  const double nx = c * ux + step * tx, ny = c * uy + step * ty;
  w = {nx, ny, L.inv_sa, L.inv_sb, inv_g2};
  const double gmax = L.g + 0.5 * L.g1 * step;
  // A = s_a u + (s_a' + step rho_a) t;  A' = d - s_b u - (s_b' + step rho_b) t.
  const double mid_u = 0.5 * (L.sa - L.sb);
  const double mid_t = 0.5 * (L.sa1 + step * L.rho_a - L.sb1 - step * L.rho_b);
  g.nx = nx;
  g.ny = ny;
  g.overlap = -gmax;
  g.ax = 0.5 * dx + mid_u * ux + mid_t * tx;
  g.ay = 0.5 * dy + mid_u * uy + mid_t * ty;
  g.bx = g.ax - dx;
  g.by = g.ay - dy;
  g.depth_limit = converged ? std::min(L.rho_a + L.rho_b, L.sa + L.sb) : 0.0;
  return gmax <= 0.0;
}

}  // namespace detail

// The tracked step of collide_ellipse_ellipse on its own, for a pair that
// touched last step: one Newton step from last step's normal w.(nx, ny), the
// square roots and quotients refined from w's reciprocals (no root, no
// division). Without branches, so that a loop over many tracked pairs
// vectorises. Returns the gap at the new normal (<= 0: touching, with w_out
// and g set), or NaN when one step cannot track the pair (the normal or a
// support half-width changed too much since the last step, or there is no
// last step): then it needs the full search, and w_out and g mean nothing.
inline double track_ellipse_contact(double dx, double dy, const EllipsePose& a, const EllipsePose& b,
                                    const ContactWarmStart& w, ContactWarmStart& w_out, ContactGeometry& g) {
  using namespace detail;
  const SupportForms f = support_forms(a, b, w.nx, w.ny);
  const double ea = 1.0 - f.qa * w.inv_sa * w.inv_sa;
  const double eb = 1.0 - f.qb * w.inv_sb * w.inv_sb;
  const GapLocal L = gap_local(dx, dy, f, w.nx, w.ny, rsqrt_series(w.inv_sa, ea), rsqrt_series(w.inv_sb, eb));
  const double eg = 1.0 - L.g2 * w.inv_g2;
  const double inv_g2 = reciprocal_series(w.inv_g2, eg);
  const double step = -L.g1 * inv_g2;
  finish(dx, dy, L, w.nx, w.ny, step, inv_g2, w_out, g);
  const double refined = std::max({std::abs(ea), std::abs(eb), std::abs(eg)});
  // (Nested selects rather than &&: the loops of them vectorise.)
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  return refined < kNearLimit ? (L.g2 < 0.0 ? (std::abs(step) < kFinalStep ? L.g + 0.5 * L.g1 * step : nan) : nan)
                              : nan;
}

// Two ellipses; (dx, dy) = centre of b minus centre of a. Paper Fig. 4(b):
// the common-normal method. For a unit direction n let A be the point of
// ellipse a whose outward normal is n and A' the point of b whose outward
// normal is -n (support points: A = c_a + M_a n / sqrt(n^T M_a n)). The gap
// along n is
//     g(n) = d.n - sqrt(n^T M_a n) - sqrt(n^T M_b n),
// and g'(n) = 0 exactly when A and A' lie on one line along n (the paper's
// "AS and A'S' on the same line"). Its maximum over n is the distance of the
// two ellipses when positive, and minus the penetration depth (the minimum
// translation that separates them) when negative; the maximiser is the
// contact normal. We find it by Newton's method on the normal's angle with
// the analytic first and second derivatives.
//
// w: in, the previous normal or separating axis of this pair and the
// reciprocals there (warm start); out, the new ones. `fresh`: the pair was
// not touching last step.
//  - A touching pair is tracked: from last step's normal, one Newton step
//    (the normal turns by ~omega dt, far below kFinalStep), with the square
//    roots and divisions refined from last step's reciprocals: no sqrt, no
//    division on this path.
//  - Otherwise, or when the step is large: cheap rejection first (any
//    direction with g > 0 is a separating axis: the last one, the line of
//    centres, the normals of the flat sides), then Newton ascent from the
//    best start with a step cap and step halving (never descending).
// Iterations are bounded; the result is never NaN, and a search that runs out
// of them says so in g.depth_limit (0).
inline bool collide_ellipse_ellipse(double dx, double dy, const EllipsePose& a, const EllipsePose& b,
                                    ContactWarmStart& w, bool fresh, ContactGeometry& g) {
  using namespace detail;
  double ux = w.nx, uy = w.ny;
  if (!fresh) {
    ContactWarmStart tracked;
    const double gap_tracked = track_ellipse_contact(dx, dy, a, b, w, tracked, g);
    if (!std::isnan(gap_tracked)) {
      w = tracked;
      return gap_tracked <= 0.0;
    }
  }
  double& nx = w.nx;
  double& ny = w.ny;

  // Starts: the warm normal and the line of centres.
  double best = gap(dx, dy, a, b, ux, uy);
  if (best > 0.0) return false;
  const double dist = std::sqrt(dx * dx + dy * dy);
  if (dist > 0.0) {
    const double cx = dx / dist, cy = dy / dist;
    const double gc = gap(dx, dy, a, b, cx, cy);
    if (gc > 0.0) {
      nx = cx;
      ny = cy;
      return false;
    }
    if (gc > best) {
      best = gc;
      ux = cx;
      uy = cy;
    }
  }
  if (fresh) {
    // The normals of the flat sides, turned from a towards b.
    for (const EllipsePose* e : {&a, &b}) {
      double sx = -e->s, sy = e->c;
      if (sx * dx + sy * dy < 0.0) {
        sx = -sx;
        sy = -sy;
      }
      const double gs = gap(dx, dy, a, b, sx, sy);
      if (gs > 0.0) {
        nx = sx;
        ny = sy;
        return false;
      }
      if (gs > best) {
        best = gs;
        ux = sx;
        uy = sy;
      }
    }
  }

  constexpr double kMaxStep = 0.3;  // rad
  GapLocal here = gap_local(dx, dy, a, b, ux, uy);
  for (int iter = 0; iter < 40; ++iter) {
    double step = here.g2 < 0.0 ? -here.g1 / here.g2 : std::copysign(kMaxStep, here.g1);
    step = std::clamp(step, -kMaxStep, kMaxStep);
    if (here.g2 < 0.0 && std::abs(step) < kSearchStep) break;
    // Move along the tangent and renormalise (a rotation by atan(step)).
    double vx, vy;
    GapLocal there;
    for (int halving = 0;; ++halving) {
      vx = ux - step * uy;
      vy = uy + step * ux;
      const double inv = 1.0 / std::sqrt(vx * vx + vy * vy);
      vx *= inv;
      vy *= inv;
      there = gap_local(dx, dy, a, b, vx, vy);
      if (there.g >= here.g || halving == 30) break;
      step *= 0.5;  // overshot: halve the step, never descend
    }
    ux = vx;
    uy = vy;
    here = there;
    if (here.g > 0.0) {  // a separating axis
      nx = ux;
      ny = uy;
      return false;
    }
  }
  const double inv_g2 = 1.0 / here.g2;
  const double newton = -here.g1 * inv_g2;
  const bool converged = here.g2 < 0.0 && std::abs(newton) < kFinalStep;
  const double step = here.g2 < 0.0 ? std::clamp(newton, -kFinalStep, kFinalStep) : 0.0;
  return finish(dx, dy, here, ux, uy, step, inv_g2, w, g, converged);
}

}  // namespace ovaldem::solver
