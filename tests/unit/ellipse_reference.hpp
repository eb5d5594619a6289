// SPDX-License-Identifier: MIT
#pragma once
// An independent reference for ellipse-ellipse contact, used by the tests.
//
// Ellipses a (centre 0) and b (centre d) overlap exactly when d lies in
// K = {x - y : x in a, y in b} (both centred at 0). The reference walks the
// boundary of K by the parametric angle tau of ellipse a: the point of a at
// tau, minus the point of b whose normal is opposite. It finds the point of
// that curve nearest to d by a dense scan and a golden-section refinement of
// the Euclidean distance. The signed distance (> 0 apart, < 0 overlapping by
// that much) and the outward normal there are the answer. Nothing here is
// shared with the solver's Newton method on the support-function gap.

#include <cmath>
#include <numbers>

namespace ovaldem::test {

struct Ellipse {
  double A, B, theta;  // semi-axes, long-axis angle
};

struct ReferenceContact {
  double signed_distance;  // > 0: gap, < 0: -overlap [m]
  double nx, ny;           // outward normal of K at the nearest point (a -> b)
};

// Point of K's boundary for parametric angle tau of ellipse a, with its
// outward unit normal; (ca, sa), (cb, sb): cos and sin of the two angles.
inline void boundary_point(const Ellipse& a, const Ellipse& b, double ca, double sa, double cb, double sb, double tau,
                           double& kx, double& ky, double& nx, double& ny) {
  // Point and normal of a in its body frame, rotated to the world.
  const double px = a.A * std::cos(tau), py = a.B * std::sin(tau);
  const double mx = a.B * std::cos(tau), my = a.A * std::sin(tau);  // normal (scaled)
  const double wpx = ca * px - sa * py, wpy = sa * px + ca * py;
  double wnx = ca * mx - sa * my, wny = sa * mx + ca * my;
  const double len = std::hypot(wnx, wny);
  wnx /= len;
  wny /= len;
  // Point of b whose outward normal is -n: in b's frame the normal is
  // proportional to (cos t / A, sin t / B).
  const double bnx = -(cb * wnx + sb * wny), bny = -(-sb * wnx + cb * wny);
  double ct = bnx * b.A, st = bny * b.B;
  const double l2 = std::hypot(ct, st);
  ct /= l2;
  st /= l2;
  const double qx = b.A * ct, qy = b.B * st;
  const double wqx = cb * qx - sb * qy, wqy = sb * qx + cb * qy;
  kx = wpx - wqx;
  ky = wpy - wqy;
  nx = wnx;
  ny = wny;
}

inline ReferenceContact reference_contact(const Ellipse& a, const Ellipse& b, double dx, double dy) {
  const double ca = std::cos(a.theta), sa = std::sin(a.theta);
  const double cb = std::cos(b.theta), sb = std::sin(b.theta);
  auto dist2 = [&](double tau) {
    double kx, ky, nx, ny;
    boundary_point(a, b, ca, sa, cb, sb, tau, kx, ky, nx, ny);
    return (dx - kx) * (dx - kx) + (dy - ky) * (dy - ky);
  };
  constexpr int kScan = 2048;
  const double h = 2.0 * std::numbers::pi / kScan;
  double best_tau = 0.0, best = dist2(0.0);
  for (int k = 1; k < kScan; ++k) {
    const double v = dist2(k * h);
    if (v < best) {
      best = v;
      best_tau = k * h;
    }
  }
  // Golden-section search around the best sample.
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = best_tau - h, hi = best_tau + h;
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = dist2(x1), f2 = dist2(x2);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - r * (hi - lo);
      f1 = dist2(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + r * (hi - lo);
      f2 = dist2(x2);
    }
  }
  const double tau = 0.5 * (lo + hi);
  double kx, ky, nx, ny;
  boundary_point(a, b, ca, sa, cb, sb, tau, kx, ky, nx, ny);
  const double dist = std::sqrt(dist2(tau));
  const double side = (dx - kx) * nx + (dy - ky) * ny;
  return {side >= 0.0 ? dist : -dist, nx, ny};
}

}  // namespace ovaldem::test
