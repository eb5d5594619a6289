#pragma once
// Contact geometry: pure functions of two shapes and their relative pose,
// returning a small struct (STYLE.md habit 1). One function per shape pair,
// named in argument order. The contact law never sees shapes.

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

}  // namespace ovaldem
