#pragma once
// Contact geometry: pure functions of two shapes and their relative pose,
// returning a small struct (STYLE.md habit 1). One function per shape pair,
// named in argument order. The contact law never sees shapes.

#include <algorithm>
#include <cmath>

namespace ovaldem {

struct ContactGeometry {
  double nx, ny;    // unit normal from the first body towards the second
  double overlap;   // penetration along the normal [m], > 0 in contact
  double ax, ay;    // contact point minus the first body's centre [m]
  double bx, by;    // contact point minus the second body's centre [m]
};

// Two disks of radii ra, rb; (dx, dy) = centre of b minus centre of a.
// Exact closed form. The contact point is the middle of the overlap.
inline bool collide_disk_disk(double dx, double dy, double ra, double rb,
                              ContactGeometry& g) {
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
inline bool collide_ellipse_line(double m12, double m22, double height, int side,
                                 ContactGeometry& g) {
  const double half = std::sqrt(m22);              // support half-height
  const double overlap = half - side * height;     // side*height: centre-line gap
  if (overlap <= 0.0) return false;
  g.nx = 0.0;
  g.ny = side;
  g.overlap = overlap;
  // Support point of the ellipse in direction n: M n / sqrt(n^T M n).
  g.ax = side * m12 / half;
  g.ay = side * half - 0.5 * side * overlap;       // middle of the overlap
  g.bx = g.by = 0.0;                               // the line has no centre
  return true;
}

// Orientation and shape matrix M = R diag(a^2, b^2) R^T of an ellipse with
// long axis along (c, s) = (cos theta, sin theta).
struct EllipsePose {
  double m11, m12, m22;
  double c, s;
};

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
// contact normal. We find it by Newton's method on the normal's angle,
// with the analytic first and second derivatives, a step cap and step
// halving (monotone ascent), from the best of a few starts.
//
// (nx, ny): in, the previous normal or separating axis of this pair (warm
// start); out, the new one. `fresh`: the pair was not touching last step, so
// also try the short-axis directions as starts. Any direction with g > 0 is a
// separating axis and ends the test at once (cheap rejection).
// Iterations are bounded; the result is never NaN.
inline bool collide_ellipse_ellipse(double dx, double dy, const EllipsePose& a,
                                    const EllipsePose& b, double& nx, double& ny, bool fresh,
                                    ContactGeometry& g) {
  auto gap = [&](double ux, double uy) {
    return dx * ux + dy * uy -
           std::sqrt(a.m11 * ux * ux + 2.0 * a.m12 * ux * uy + a.m22 * uy * uy) -
           std::sqrt(b.m11 * ux * ux + 2.0 * b.m12 * ux * uy + b.m22 * uy * uy);
  };
  // Starts: the warm normal and the line of centres.
  double ux = nx, uy = ny;
  double best = gap(ux, uy);
  if (best > 0.0) return false;
  const double dist = std::sqrt(dx * dx + dy * dy);
  if (dist > 0.0) {
    const double cx = dx / dist, cy = dy / dist;
    const double gc = gap(cx, cy);
    if (gc > 0.0) {
      nx = cx;
      ny = cy;
      return false;
    }
    if (gc > best) { best = gc; ux = cx; uy = cy; }
  }
  if (fresh) {
    // The normals of the flat sides, turned from a towards b.
    for (const EllipsePose* e : {&a, &b}) {
      double sx = -e->s, sy = e->c;
      if (sx * dx + sy * dy < 0.0) { sx = -sx; sy = -sy; }
      const double gs = gap(sx, sy);
      if (gs > 0.0) { nx = sx; ny = sy; return false; }
      if (gs > best) { best = gs; ux = sx; uy = sy; }
    }
  }

  // Newton ascent on the angle phi of u = (cos phi, sin phi), t = du/dphi.
  // With q = u^T M u, p = u^T M t, r = t^T M t and s = sqrt(q):
  //   s' = p / s,   s'' = (r - q) / s - p^2 / s^3.
  struct Local { double g, g1, g2; };
  auto local = [&](double vx, double vy) {
    const double tx = -vy, ty = vx;
    const double qa = a.m11 * vx * vx + 2.0 * a.m12 * vx * vy + a.m22 * vy * vy;
    const double pa = a.m11 * vx * tx + a.m12 * (vx * ty + vy * tx) + a.m22 * vy * ty;
    const double ra = a.m11 * tx * tx + 2.0 * a.m12 * tx * ty + a.m22 * ty * ty;
    const double qb = b.m11 * vx * vx + 2.0 * b.m12 * vx * vy + b.m22 * vy * vy;
    const double pb = b.m11 * vx * tx + b.m12 * (vx * ty + vy * tx) + b.m22 * vy * ty;
    const double rb = b.m11 * tx * tx + 2.0 * b.m12 * tx * ty + b.m22 * ty * ty;
    const double sa = std::sqrt(qa), sb = std::sqrt(qb);
    const double dn = dx * vx + dy * vy, dt = dx * tx + dy * ty;
    return Local{dn - sa - sb, dt - pa / sa - pb / sb,
                 -dn - (ra - qa) / sa + pa * pa / (qa * sa) - (rb - qb) / sb + pb * pb / (qb * sb)};
  };
  constexpr double kMaxStep = 0.3;     // rad
  constexpr double kTolerance = 1e-10; // rad
  Local here = local(ux, uy);
  for (int iter = 0; iter < 40; ++iter) {
    double step = here.g2 < 0.0 ? -here.g1 / here.g2 : std::copysign(kMaxStep, here.g1);
    step = std::clamp(step, -kMaxStep, kMaxStep);
    if (std::abs(step) < kTolerance) break;
    // Move along the tangent and renormalise (a rotation by atan(step)).
    double vx, vy;
    Local there;
    for (;;) {
      vx = ux - step * uy;
      vy = uy + step * ux;
      const double inv = 1.0 / std::sqrt(vx * vx + vy * vy);
      vx *= inv;
      vy *= inv;
      there = local(vx, vy);
      if (there.g >= here.g || std::abs(step) < kTolerance) break;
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

  nx = ux;
  ny = uy;
  const double qa = a.m11 * ux * ux + 2.0 * a.m12 * ux * uy + a.m22 * uy * uy;
  const double qb = b.m11 * ux * ux + 2.0 * b.m12 * ux * uy + b.m22 * uy * uy;
  const double sa = std::sqrt(qa), sb = std::sqrt(qb);
  // Support points A (of a, normal u) and A' (of b, normal -u), relative to
  // the centre of a; the contact point is midway between them.
  const double ax = (a.m11 * ux + a.m12 * uy) / sa, ay = (a.m12 * ux + a.m22 * uy) / sa;
  const double bx = dx - (b.m11 * ux + b.m12 * uy) / sb, by = dy - (b.m12 * ux + b.m22 * uy) / sb;
  g.nx = ux;
  g.ny = uy;
  g.overlap = -here.g;
  g.ax = 0.5 * (ax + bx);
  g.ay = 0.5 * (ay + by);
  g.bx = g.ax - dx;
  g.by = g.ay - dy;
  return true;
}

}  // namespace ovaldem
