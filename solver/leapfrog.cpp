// SPDX-License-Identifier: MIT
#include "solver/leapfrog.hpp"

#include <cmath>

#include "solver/simd.hpp"

namespace ovaldem::solver {

namespace {

// Inlined into each clone of the kernels below (simd.hpp).
template <bool kOvals>
[[gnu::always_inline]] inline LeapfrogResult leapfrog(const LeapfrogJob& job, std::size_t begin, std::size_t n,
                                                      const LeapfrogScratch& s) {
  Particles& p = job.particles;
  const double dt = job.dt, gx = job.gravity_x, gy = job.gravity_y;
  // Viscous damping a = -c v, semi-implicit: v' = ((1 - c dt/2) v + a dt) / (1 + c dt/2);
  // with c = 0 exactly the undamped update.
  const double keep = 1.0 - 0.5 * job.damping * dt, gain = 1.0 / (1.0 + 0.5 * job.damping * dt);
  double* __restrict x = p.x.data() + begin;
  double* __restrict y = p.y.data() + begin;
  double* __restrict vx = p.vx.data() + begin;
  double* __restrict vy = p.vy.data() + begin;
  double* __restrict w = p.omega.data() + begin;
  double* __restrict theta = p.theta.data() + begin;
  double* __restrict cos_t = p.cos_t.data() + begin;
  double* __restrict sin_t = p.sin_t.data() + begin;
  double* __restrict m11 = p.m11.data() + begin;
  double* __restrict m12 = p.m12.data() + begin;
  double* __restrict m22 = p.m22.data() + begin;
  const double* fx = s.fx;
  const double* fy = s.fy;
  const double* torque = s.torque;
  const double* inv_mass = p.inv_mass.data() + begin;
  const double* inv_inertia = p.inv_inertia.data() + begin;
  const double* a = p.semi_major.data() + begin;
  const double* b = p.semi_minor.data() + begin;
  const float* xb = job.x_built + begin;
  const float* yb = job.y_built + begin;
  const float* theta_b = job.theta_built + begin;
  double checksum = 0.0;
  long moved = 0;
#pragma omp simd reduction(+ : checksum) reduction(| : moved)
  for (std::size_t m = 0; m < n; ++m) {
    const bool glued = s.glued[m] != 0.0;
    const bool pushed = inv_mass[m] > 0.0;  // inv_mass == 0 locks translation
    const double vx_free = pushed ? (keep * vx[m] + (fx[m] * inv_mass[m] + gx) * dt) * gain : vx[m];
    const double vy_free = pushed ? (keep * vy[m] + (fy[m] * inv_mass[m] + gy) * dt) * gain : vy[m];
    const double vxn = glued ? s.plate_vx[m] : vx_free;
    const double vyn = glued ? s.plate_vy[m] : vy_free;
    const double xn = x[m] + vxn * dt, yn = y[m] + vyn * dt;
    const double w_free = (keep * w[m] + torque[m] * inv_inertia[m] * dt) * gain;
    const double wn = glued ? 0.0 : w_free;
    const double turn = wn * dt;
    vx[m] = vxn;
    vy[m] = vyn;
    x[m] = xn;
    y[m] = yn;
    w[m] = wn;
    theta[m] = glued ? theta[m] : theta[m] + turn;
    checksum += glued ? 0.0 : xn + yn + wn;
    const double ex = xn - xb[m], ey = yn - yb[m];
    moved |= ex * ex + ey * ey > job.moved_limit2 ? 1 : 0;
    if constexpr (kOvals) {
      // Rotate (cos, sin) by the small angle `turn` (|turn| << 1e-2 rad at
      // any stable dt) by its Taylor series, so no trigonometry runs per
      // step; the truncation error is below turn^6 / 720. One Newton step
      // then brings |(c, s)| back to 1. Disks and glued elements keep theirs.
      const double t2 = turn * turn;
      const double ct = 1.0 - t2 * (0.5 - t2 / 24.0);
      const double st = turn * (1.0 - t2 * (1.0 / 6.0 - t2 / 120.0));
      const double c = cos_t[m] * ct - sin_t[m] * st;
      const double sn = sin_t[m] * ct + cos_t[m] * st;
      const double renorm = 1.5 - 0.5 * (c * c + sn * sn);
      const bool turns = !glued && a[m] != b[m];
      moved |= turns && std::abs(theta[m] - theta_b[m]) > job.turn_limit ? 1 : 0;
      const double cn = turns ? c * renorm : cos_t[m];
      const double sn_new = turns ? sn * renorm : sin_t[m];
      const ShapeMatrix shape = shape_matrix(a[m] * a[m], b[m] * b[m], cn, sn_new);
      cos_t[m] = cn;
      sin_t[m] = sn_new;
      m11[m] = turns ? shape.m11 : m11[m];
      m12[m] = turns ? shape.m12 : m12[m];
      m22[m] = turns ? shape.m22 : m22[m];
    }
  }
  return {checksum, moved != 0};
}

OVALDEM_SIMD_KERNEL(LeapfrogResult, leapfrog_disks,
                    (const LeapfrogJob& job, std::size_t begin, std::size_t n, const LeapfrogScratch& s),
                    (job, begin, n, s), { return leapfrog<false>(job, begin, n, s); })

OVALDEM_SIMD_KERNEL(LeapfrogResult, leapfrog_ovals,
                    (const LeapfrogJob& job, std::size_t begin, std::size_t n, const LeapfrogScratch& s),
                    (job, begin, n, s), { return leapfrog<true>(job, begin, n, s); })

}  // namespace

LeapfrogResult leapfrog_block(const LeapfrogJob& job, std::size_t begin, std::size_t end,
                              const LeapfrogScratch& scratch) {
  return job.ovals ? leapfrog_ovals(job, begin, end - begin, scratch)
                   : leapfrog_disks(job, begin, end - begin, scratch);
}

}  // namespace ovaldem::solver
