// SPDX-License-Identifier: MIT
#include "solver/pair_forces.hpp"

#include <algorithm>
#include <cmath>

#include "solver/collide.hpp"
#include "solver/contact_kinematics.hpp"
#include "solver/simd.hpp"

namespace ovaldem::solver {

namespace {

using Index = std::int32_t;

void store_geometry(PairScratch& s, std::size_t m, const ContactGeometry& g, bool touch) {
  s.touch[m] = touch ? 1 : 0;
  s.overlap[m] = touch ? g.overlap : 0.0;
  s.nx[m] = g.nx;
  s.ny[m] = g.ny;
  s.ax[m] = g.ax;
  s.ay[m] = g.ay;
  s.bx[m] = g.bx;
  s.by[m] = g.by;
  s.depth[m] = touch ? g.depth_limit : 0.0;
}

// Centre offsets (j's image minus i) of the block's pairs.
OVALDEM_SIMD_KERNEL(void, offsets,
                    (const Particles& p, const ContactPairs& pairs, double width, std::size_t begin, std::size_t n,
                     PairScratch& s),
                    (p, pairs, width, begin, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      const std::int8_t* wrap = pairs.wrap.data() + begin;
                      const double* x = p.x.data();
                      const double* y = p.y.data();
                      _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                        s.dx[m] = x[J[m]] + wrap[m] * width - x[I[m]];
                        s.dy[m] = y[J[m]] - y[I[m]];
                      }
                    })

// collide_disk_disk for every pair of the block, without branches.
OVALDEM_SIMD_KERNEL(void, disk_geometry,
                    (const Particles& p, const ContactPairs& pairs, std::size_t begin, std::size_t n, PairScratch& s),
                    (p, pairs, begin, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      const double* r = p.semi_major.data();
                      _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                        const double dx = s.dx[m], dy = s.dy[m];
                        const double ri = r[I[m]], rj = r[J[m]];
                        const double reach = ri + rj;
                        const double d2 = dx * dx + dy * dy;
                        const double d = std::sqrt(d2);
                        const bool apart = !(d > 0.0);  // coincident centres: any normal will do
                        const double nx = apart ? 1.0 : dx / d, ny = apart ? 0.0 : dy / d;
                        const bool touch = d2 < reach * reach;
                        const double overlap = touch ? reach - d : 0.0;
                        const double arm_a = ri - 0.5 * overlap, arm_b = rj - 0.5 * overlap;
                        s.touch[m] = touch ? 1.0 : 0.0;
                        s.overlap[m] = overlap;
                        s.nx[m] = nx;
                        s.ny[m] = ny;
                        s.ax[m] = arm_a * nx;
                        s.ay[m] = arm_a * ny;
                        s.bx[m] = -arm_b * nx;
                        s.by[m] = -arm_b * ny;
                        s.depth[m] = reach;  // (where apart the overlap is 0: never beyond it)
                      }
                    })

// The narrow phase of an assembly with ovals for every pair of the block at
// once, without branches (vectorises): each pair is tracked as if it had
// touched last step and tested against last step's separating axis as if it
// had not, and the answer that applies is kept. Touching last step: the
// tracked step, unless it cannot track the pair. Not touching: apart while
// last step's axis still separates them (a pair new to the list starts from
// the line of centres, which separates every pair whose auxiliary circles
// are apart: paper section 2's cheap test, here without loading the radii).
// The rest are flagged for the full search. Every pair's warm start is
// written back (changed only where tracked). Of the elements the pass loads
// only the two shape matrices (no radii, no test for disks: those pairs of
// a mixed assembly are redone after it).
OVALDEM_SIMD_KERNEL(void, ellipse_pass,
                    (const Particles& p, ContactPairs& pairs, std::size_t begin, std::size_t n, PairScratch& s),
                    (p, pairs, begin, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      double* w_nx = pairs.warm_nx.data() + begin;
                      double* w_ny = pairs.warm_ny.data() + begin;
                      double* w_sa = pairs.warm_inv_sa.data() + begin;
                      double* w_sb = pairs.warm_inv_sb.data() + begin;
                      double* w_g2 = pairs.warm_inv_g2.data() + begin;
                      const double *m11 = p.m11.data(), *m12 = p.m12.data(), *m22 = p.m22.data();
                      _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                        const Index i = I[m], j = J[m];
                        const double dx = s.dx[m], dy = s.dy[m];
                        const EllipsePose pa{m11[i], m12[i], m22[i], 0.0, 0.0};
                        const EllipsePose pb{m11[j], m12[j], m22[j], 0.0, 0.0};
                        const ContactWarmStart w{w_nx[m], w_ny[m], w_sa[m], w_sb[m], w_g2[m]};
                        ContactWarmStart tracked;
                        ContactGeometry g;
                        const double gap_tracked = track_ellipse_contact(dx, dy, pa, pb, w, tracked, g);
                        // (Selects of numbers, no && or ||: GCC vectorises those.)
                        const double was_touching = s.was_touching[m];
                        const double tracks = gap_tracked == gap_tracked ? was_touching : 0.0;  // not NaN
                        const double apart_on_axis =
                            (1.0 - was_touching) * detail::separates(dx, dy, pa, pb, w.nx, w.ny);
                        const bool touch = (gap_tracked <= 0.0 ? tracks : 0.0) > 0.0;
                        const bool renew = tracks > 0.0;
                        s.search[m] = 1.0 - tracks - apart_on_axis;  // (tracks and apart_on_axis: 0 or 1, never both)
                        s.touch[m] = touch ? 1.0 : 0.0;
                        s.overlap[m] = touch ? g.overlap : 0.0;
                        s.nx[m] = touch ? g.nx : 1.0;
                        s.ny[m] = touch ? g.ny : 0.0;
                        s.ax[m] = touch ? g.ax : 0.0;
                        s.ay[m] = touch ? g.ay : 0.0;
                        s.bx[m] = touch ? g.bx : 0.0;
                        s.by[m] = touch ? g.by : 0.0;
                        s.depth[m] = touch ? g.depth_limit : 0.0;
                        w_nx[m] = renew ? tracked.nx : w.nx;
                        w_ny[m] = renew ? tracked.ny : w.ny;
                        w_sa[m] = renew ? tracked.inv_sa : w.inv_sa;
                        w_sb[m] = renew ? tracked.inv_sb : w.inv_sb;
                        w_g2[m] = renew ? tracked.inv_g2 : w.inv_g2;
                      }
                    })

// ellipse_pass for pairs [first, n) of the block, none of which touched last
// step (a block's tail: the list keeps its touching pairs first), with
// ellipse_pass's results for them: apart while last step's axis separates
// them, else flagged for the full search; their warm starts stay.
OVALDEM_SIMD_KERNEL(void, apart_pass,
                    (const Particles& p, const ContactPairs& pairs, std::size_t begin, std::size_t first, std::size_t n,
                     PairScratch& s),
                    (p, pairs, begin, first, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      const double* w_nx = pairs.warm_nx.data() + begin;
                      const double* w_ny = pairs.warm_ny.data() + begin;
                      const double *m11 = p.m11.data(), *m12 = p.m12.data(), *m22 = p.m22.data();
                      _Pragma("omp simd") for (std::size_t m = first; m < n; ++m) {
                        const Index i = I[m], j = J[m];
                        const EllipsePose pa{m11[i], m12[i], m22[i], 0.0, 0.0};
                        const EllipsePose pb{m11[j], m12[j], m22[j], 0.0, 0.0};
                        s.search[m] = 1.0 - detail::separates(s.dx[m], s.dy[m], pa, pb, w_nx[m], w_ny[m]);
                        s.touch[m] = 0.0;
                        s.overlap[m] = 0.0;
                        s.nx[m] = 1.0;
                        s.ny[m] = 0.0;
                        s.ax[m] = s.ay[m] = s.bx[m] = s.by[m] = 0.0;
                        s.depth[m] = 0.0;
                      }
                    })

// One past the last set flag of [0, n), rounded up to a multiple of 8 pairs
// (at most n): the step of the vector loops (8 pairs with 32-bit indices),
// so that neither part of a block of 128 leaves pairs to a scalar
// remainder loop, which costs more than the vector loop's work it saves.
std::size_t head_end(const double* flags, std::size_t n) {
  constexpr std::size_t kStep = 8;
  std::size_t end = n;
  while (end > 0 && flags[end - 1] == 0.0) --end;
  return std::min(n, (end + kStep - 1) / kStep * kStep);
}

// Flags as doubles (PairScratch) from the pairs' bytes and back, and how
// many are set: loops of their own, vectorised (in a loop of doubles the
// bytes' stores would make the compiler assume any double may change).
OVALDEM_SIMD_KERNEL(void, flags_from_bytes,
                    (const std::uint8_t* __restrict bytes, std::size_t n, double* __restrict flags), (bytes, n, flags),
                    { _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) flags[m] = bytes[m]; })

OVALDEM_SIMD_KERNEL(void, bytes_from_flags,
                    (const double* __restrict flags, std::size_t n, std::uint8_t* __restrict bytes), (flags, n, bytes),
                    { _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) bytes[m] = flags[m] > 0.0 ? 1 : 0; })

OVALDEM_SIMD_KERNEL(double, flags_set, (const double* flags, std::size_t n), (flags, n), {
  double set = 0.0;
  _Pragma("omp simd reduction(+ : set)") for (std::size_t m = 0; m < n; ++m) set += flags[m];
  return set;
})

// Assemblies with ovals: the vectorised pass, then one pair at a time what
// it could not settle (rarely more than a few pairs a block; most blocks of
// a bed at rest have none, and the scan is skipped). In a mixed assembly a
// pair of two disks takes the closed form instead, whatever the pass made
// of it (such a pair's warm start is never read).
void ellipse_geometry(const Particles& p, ContactPairs& pairs, bool mixed, std::size_t begin, std::size_t n,
                      PairScratch& s) {
  flags_from_bytes(pairs.touching.data() + begin, n, s.was_touching);
  const std::size_t head = head_end(s.was_touching, n);
  ellipse_pass(p, pairs, begin, head, s);
  apart_pass(p, pairs, begin, head, n, s);
  if (!mixed && flags_set(s.search, n) == 0.0) return;
  const double *a = p.semi_major.data(), *b = p.semi_minor.data();
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = begin + m;
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    if (mixed && a[i] == b[i] && a[j] == b[j]) {
      ContactGeometry g{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
      store_geometry(s, m, g, collide_disk_disk(s.dx[m], s.dy[m], a[i], a[j], g));
      continue;
    }
    if (s.search[m] == 0.0) continue;
    const EllipsePose pi{p.m11[i], p.m12[i], p.m22[i], p.cos_t[i], p.sin_t[i]};
    const EllipsePose pj{p.m11[j], p.m12[j], p.m22[j], p.cos_t[j], p.sin_t[j]};
    ContactWarmStart w = pairs.warm(k);
    ContactGeometry g;
    const bool touch = collide_ellipse_ellipse(s.dx[m], s.dy[m], pi, pj, w, !pairs.touching[k], g);
    pairs.set_warm(k, w);
    if (touch) store_geometry(s, m, g, true);
  }
}

// The contact law for every pair of the block (paper Fig. 3), into the
// pairs' force slots, and the energy each dissipated; the history of pairs
// that are not in contact is dropped (their springs are 0: a new contact
// starts unloaded).
OVALDEM_SIMD_KERNEL(void, contact_law_block,
                    (const Particles& p, ContactPairs& pairs, PairForces& out, const ContactLaw& law, double dt,
                     std::size_t begin, std::size_t n, PairScratch& s),
                    (p, pairs, out, law, dt, begin, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      double* spring = pairs.spring.data() + begin;
                      const std::size_t M = pairs.size();  // where the second bodies' torques start
                      double* fx = out.fx.data() + begin;
                      double* fy = out.fy.data() + begin;
                      double* torque_i = out.torque.data() + begin;
                      double* torque_j = out.torque.data() + M + begin;
                      const double *vx = p.vx.data(), *vy = p.vy.data(), *w = p.omega.data();
                      _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                        const Index i = I[m], j = J[m];
                        const bool touch = s.touch[m] > 0.0;
                        const ContactGeometry g{s.nx[m], s.ny[m], s.overlap[m], s.ax[m],
                                                s.ay[m], s.bx[m], s.by[m],      s.depth[m]};
                        const ContactKinematics k = kinematics(g, vx[i], vy[i], w[i], vx[j], vy[j], w[j]);
                        const double before = spring[m];
                        double elongation = before;
                        const ContactForce law_force =
                            contact_force(law, g.overlap, k.approach_rate, k.slip_rate, dt, elongation);
                        const ContactForce f{touch ? law_force.normal : 0.0, touch ? law_force.tangential : 0.0};
                        const double after = touch ? elongation : 0.0;  // contact opened: its history is dropped
                        const Force2 F = force_on_first(g, f);
                        const ContactLosses lost =
                            contact_losses(law, g.overlap, k.approach_rate, k.slip_rate, dt, f, before, after);
                        s.loss_n[m] = lost.normal;
                        s.loss_t[m] = lost.tangential;
                        s.loss_s[m] = lost.sliding;
                        s.fn[m] = f.normal;
                        fx[m] = F.x;
                        fy[m] = F.y;
                        torque_i[m] = g.ax * F.y - g.ay * F.x;
                        torque_j[m] = -(g.bx * F.y - g.by * F.x);
                        spring[m] = after;
                      }
                    })

// One pair's rolling resistance, of effective radius r_eff: the torque
// r_eff F_r added to the first body's and taken from the second's, its
// losses, and its spring (dropped where the contact opened).
inline void roll_pair(const RollingLaw& law, double dt, bool touch, double fn, double r_eff, double w_i, double w_j,
                      double& spring, double& torque_i, double& torque_j, double& lost) {
  const double rate = r_eff * (w_j - w_i);
  const double before = spring;
  double rolled = before;
  const double law_force = rolling_force(law, fn, rate, dt, rolled);
  const double force = touch ? law_force : 0.0;
  const double after = touch ? rolled : 0.0;
  lost = rolling_losses(law, rate, dt, force, before, after).total();
  torque_i += r_eff * force;
  torque_j -= r_eff * force;
  spring = after;
}

// The rolling resistance of every pair of the block (rolling_law.hpp),
// after the law. R* is the effective radius of the two surfaces' radii of
// curvature at the contact: of two disks R_i R_j / (R_i + R_j) (LAMMPS'
// R_eff); of an oval, the ellipse's radius of curvature where its outward
// normal is the common normal (ellipse_curvature_radius_cos, from the
// cosine of the normal to the long axis: no trigonometry). A loop for each
// (GCC 12 does not vectorise the select between the two).
OVALDEM_SIMD_KERNEL(void, rolling_block,
                    (const Particles& p, ContactPairs& pairs, PairForces& out, const RollingLaw& law, double dt,
                     bool disks, std::size_t begin, std::size_t n, PairScratch& s),
                    (p, pairs, out, law, dt, disks, begin, n, s), {
                      const Index* I = pairs.i.data() + begin;
                      const Index* J = pairs.j.data() + begin;
                      double* spring = pairs.rolling.data() + begin;
                      const std::size_t M = pairs.size();
                      double* torque_i = out.torque.data() + begin;
                      double* torque_j = out.torque.data() + M + begin;
                      const double *a = p.semi_major.data(), *b = p.semi_minor.data(), *w = p.omega.data();
                      const double *cos_t = p.cos_t.data(), *sin_t = p.sin_t.data();
                      if (disks) {
                        _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                          const Index i = I[m], j = J[m];
                          roll_pair(law, dt, s.touch[m] > 0.0, s.fn[m], effective_radius(a[i], a[j]), w[i], w[j],
                                    spring[m], torque_i[m], torque_j[m], s.loss_r[m]);
                        }
                        return;
                      }
                      _Pragma("omp simd") for (std::size_t m = 0; m < n; ++m) {
                        const Index i = I[m], j = J[m];
                        const double rho_i =
                            ellipse_curvature_radius_cos(a[i], b[i], s.nx[m] * cos_t[i] + s.ny[m] * sin_t[i]);
                        const double rho_j =
                            ellipse_curvature_radius_cos(a[j], b[j], s.nx[m] * cos_t[j] + s.ny[m] * sin_t[j]);
                        roll_pair(law, dt, s.touch[m] > 0.0, s.fn[m], effective_radius(rho_i, rho_j), w[i], w[j],
                                  spring[m], torque_i[m], torque_j[m], s.loss_r[m]);
                      }
                    })

// How far the block's worst contact is beyond its valid depth, overlap -
// ratio x depth limit (<= 0 for all: every geometry holds; 0 where apart).
// A loop of its own: a max reduction in the law's loop keeps GCC 12 from
// vectorising that.
OVALDEM_SIMD_KERNEL(double, worst_excess, (std::size_t n, double ratio, const PairScratch& s), (n, ratio, s), {
  double worst = 0.0;
  _Pragma("omp simd reduction(max : worst)") for (std::size_t m = 0; m < n; ++m) worst =
      std::max(worst, s.overlap[m] - ratio * s.depth[m]);
  return worst;
})

// The sums of the block's dissipated energies, each in eight interleaved
// running sums (pair m goes to lane m mod 8) added in lane order at the
// end: independent chains of additions that vectorise at any width, and
// the same bits at every SIMD level (no lane's order of additions depends
// on it). One running sum would cost an addition's latency per pair.
OVALDEM_SIMD_KERNEL(ContactLosses, dissipated, (std::size_t n, const PairScratch& s), (n, s), {
  constexpr std::size_t kLanes = 8;
  double ln[kLanes] = {}, lt[kLanes] = {}, ls[kLanes] = {};
  std::size_t m = 0;
  for (; m + kLanes <= n; m += kLanes) {
    _Pragma("omp simd") for (std::size_t l = 0; l < kLanes; ++l) {
      ln[l] += s.loss_n[m + l];
      lt[l] += s.loss_t[m + l];
      ls[l] += s.loss_s[m + l];
    }
  }
  for (std::size_t l = 0; m + l < n; ++l) {
    ln[l] += s.loss_n[m + l];
    lt[l] += s.loss_t[m + l];
    ls[l] += s.loss_s[m + l];
  }
  ContactLosses sum;
  for (std::size_t l = 0; l < kLanes; ++l) {
    sum.normal += ln[l];
    sum.tangential += lt[l];
    sum.sliding += ls[l];
  }
  return sum;
})

// The sum of the block's rolling losses, as `dissipated` takes the others.
OVALDEM_SIMD_KERNEL(double, rolling_dissipated, (std::size_t n, const PairScratch& s), (n, s), {
  constexpr std::size_t kLanes = 8;
  double lr[kLanes] = {};
  std::size_t m = 0;
  for (; m + kLanes <= n; m += kLanes) {
    _Pragma("omp simd") for (std::size_t l = 0; l < kLanes; ++l) lr[l] += s.loss_r[m + l];
  }
  for (std::size_t l = 0; m + l < n; ++l) lr[l] += s.loss_r[m + l];
  double sum = 0.0;
  for (std::size_t l = 0; l < kLanes; ++l) sum += lr[l];
  return sum;
})

}  // namespace

void pair_forces_block(const PairForceJob& job, std::size_t begin, std::size_t end, PairScratch& s,
                       PairBlockResult& result) {
  const Particles& p = job.particles;
  const std::size_t n = end - begin;
  offsets(p, job.pairs, job.width, begin, n, s);
  if (job.shapes == Particles::Shapes::kDisks)
    disk_geometry(p, job.pairs, begin, n, s);
  else
    ellipse_geometry(p, job.pairs, job.shapes == Particles::Shapes::kMixed, begin, n, s);

  result = PairBlockResult{};
  // The law over the pairs up to the block's last contact (the list keeps a
  // block's touching pairs first); the pairs beyond are apart, without force
  // or spring (as the law leaves them: a contact that opens drops its spring).
  const std::size_t contacts_end = head_end(s.touch, n);
  contact_law_block(p, job.pairs, job.forces, job.law, job.dt, begin, contacts_end, s);
  const bool rolls = job.law.rolling.on();
  if (rolls)
    rolling_block(p, job.pairs, job.forces, job.law.rolling, job.dt, job.shapes == Particles::Shapes::kDisks, begin,
                  contacts_end, s);
  const std::size_t M = job.pairs.size();
  for (std::size_t k = begin + contacts_end; k < begin + n; ++k) {
    job.forces.fx[k] = job.forces.fy[k] = job.forces.torque[k] = job.forces.torque[M + k] = 0.0;
    job.pairs.spring[k] = 0.0;
    if (rolls) job.pairs.rolling[k] = 0.0;
  }
  bytes_from_flags(s.touch, n, job.pairs.touching.data() + begin);
  if (worst_excess(contacts_end, job.max_overlap_ratio, s) > 0.0) {  // the run stops: name the first such pair
    for (std::size_t m = 0; m < n; ++m)
      if (s.touch[m] && s.overlap[m] > job.max_overlap_ratio * s.depth[m]) {
        result.runaway = static_cast<std::int64_t>(begin + m);
        result.runaway_overlap = s.overlap[m];
        result.runaway_depth = s.depth[m];
        return;
      }
  }
  result.dissipated = dissipated(contacts_end, s);
  if (rolls) result.dissipated.rolling = rolling_dissipated(contacts_end, s);

  if (PairGeometry* g = job.geometry) {
    for (std::size_t m = 0; m < n; ++m) {
      const std::size_t k = begin + m;
      g->overlap[k] = s.touch[m] > 0.0 ? s.overlap[m] : 0.0;
      g->nx[k] = s.nx[m];
      g->ny[k] = s.ny[m];
      g->ax[k] = s.ax[m];
      g->ay[k] = s.ay[m];
      g->bx[k] = s.bx[m];
      g->by[k] = s.by[m];
    }
  }
  if (job.energy) {
    const double kn = job.law.kn, kt = job.law.kt;
    for (std::size_t m = 0; m < n; ++m) {
      if (!s.touch[m]) continue;
      const double xi = job.pairs.spring[begin + m];
      result.elastic += 0.5 * (kn * s.overlap[m] * s.overlap[m] + kt * xi * xi);
      if (rolls) {
        const double stored = rolling_energy(job.law.rolling, job.pairs.rolling[begin + m]);
        result.elastic += stored;
        result.rolling_energy += stored;
      }
      result.overlap_sum += s.overlap[m];
      ++result.contacts;
      result.depth_ratio = std::max(result.depth_ratio, s.overlap[m] / s.depth[m]);
    }
  }
  if (!job.stress) return;
  double sxx = 0.0, syy = 0.0, sxy = 0.0, syx = 0.0;  // sum of F (x) branch
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = begin + m;
    if (!s.touch[m]) continue;
    const auto i = static_cast<std::size_t>(job.pairs.i[k]);
    const auto j = static_cast<std::size_t>(job.pairs.j[k]);
    if (p.layer[i] != kFree && p.layer[j] != kFree) continue;  // inside a glued layer
    const double Fx = job.forces.fx[k], Fy = job.forces.fy[k];
    sxx += Fx * s.dx[m];
    syy += Fy * s.dy[m];
    sxy += Fx * s.dy[m];
    syx += Fy * s.dx[m];
  }
  result.stress = {sxx, syy, sxy, syx};
}

}  // namespace ovaldem::solver
