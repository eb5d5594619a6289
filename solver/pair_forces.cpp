#include "solver/pair_forces.hpp"

#include <cmath>

#include "solver/collide.hpp"
#include "solver/contact_kinematics.hpp"

// The vectorising passes: an AVX2 clone beside the baseline one, chosen by
// the CPU at load time.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define OVALDEM_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define OVALDEM_SIMD_CLONES
#endif

namespace ovaldem {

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
}

// Centre offsets (j's image minus i) of the block's pairs.
OVALDEM_SIMD_CLONES
void offsets(const Particles& p, const ContactPairs& pairs, std::size_t begin, std::size_t n,
             PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  const double* shift = pairs.shift.data() + begin;
  const double* x = p.x.data();
  const double* y = p.y.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    s.dx[m] = x[J[m]] + shift[m] - x[I[m]];
    s.dy[m] = y[J[m]] - y[I[m]];
  }
}

// collide_disk_disk for every pair of the block, without branches.
OVALDEM_SIMD_CLONES
void disk_geometry(const Particles& p, const ContactPairs& pairs, std::size_t begin, std::size_t n,
                   PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  const double* r = p.semi_major.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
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
    s.touch[m] = touch ? 1 : 0;
    s.overlap[m] = overlap;
    s.nx[m] = nx;
    s.ny[m] = ny;
    s.ax[m] = arm_a * nx;
    s.ay[m] = arm_a * ny;
    s.bx[m] = -arm_b * nx;
    s.by[m] = -arm_b * ny;
  }
}

// track_ellipse_contact for the tracked pairs of the block, side by side.
OVALDEM_SIMD_CLONES
void track_touching(const Particles& p, const ContactPairs& pairs, std::size_t begin, int count,
                    PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  const ContactWarmStart* warm = pairs.warm.data() + begin;
  const double *m11 = p.m11.data(), *m12 = p.m12.data(), *m22 = p.m22.data();
#pragma omp simd
  for (int q = 0; q < count; ++q) {
    const auto m = static_cast<std::size_t>(s.tracked[q]);  // 64-bit: gathers vectorise
    const auto i = static_cast<std::size_t>(I[m]), j = static_cast<std::size_t>(J[m]);
    const EllipsePose a{m11[i], m12[i], m22[i], 0.0, 0.0};
    const EllipsePose b{m11[j], m12[j], m22[j], 0.0, 0.0};
    ContactWarmStart w_out;
    ContactGeometry g;
    s.tracked_gap[q] = track_ellipse_contact(s.dx[m], s.dy[m], a, b, warm[m], w_out, g);
    s.warm[0][q] = w_out.nx;
    s.warm[1][q] = w_out.ny;
    s.warm[2][q] = w_out.inv_sa;
    s.warm[3][q] = w_out.inv_sb;
    s.warm[4][q] = w_out.inv_g2;
    s.geometry[0][q] = g.overlap;
    s.geometry[1][q] = g.nx;
    s.geometry[2][q] = g.ny;
    s.geometry[3][q] = g.ax;
    s.geometry[4][q] = g.ay;
    s.geometry[5][q] = g.bx;
    s.geometry[6][q] = g.by;
  }
}

// The gap along last step's separating axis for the checked pairs (the
// first test of collide_ellipse_ellipse for a pair that was not touching).
OVALDEM_SIMD_CLONES
void gap_along_warm_axis(const Particles& p, const ContactPairs& pairs, std::size_t begin,
                         int count, PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  const ContactWarmStart* warm = pairs.warm.data() + begin;
  const double *m11 = p.m11.data(), *m12 = p.m12.data(), *m22 = p.m22.data();
#pragma omp simd
  for (int q = 0; q < count; ++q) {
    const auto m = static_cast<std::size_t>(s.checked[q]);
    const auto i = static_cast<std::size_t>(I[m]), j = static_cast<std::size_t>(J[m]);
    const EllipsePose a{m11[i], m12[i], m22[i], 0.0, 0.0};
    const EllipsePose b{m11[j], m12[j], m22[j], 0.0, 0.0};
    s.gap[q] = detail::gap(s.dx[m], s.dy[m], a, b, warm[m].nx, warm[m].ny);
  }
}

// What each pair of an assembly with ovals needs, as a number (the loop
// vectorises): both disks, the closed form; auxiliary circles apart, nothing
// (no contact); else touching last step, tracking; else the separating-axis
// check. Every pair starts out apart.
constexpr double kDiskPair = 0.0, kAuxApart = 1.0, kTrack = 2.0, kCheck = 3.0;

OVALDEM_SIMD_CLONES
void classify_pairs(const Particles& p, const ContactPairs& pairs, std::size_t begin,
                    std::size_t n, PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  const std::int32_t* touching = pairs.touching.data() + begin;
  const double* a = p.semi_major.data();
  const double* b = p.semi_minor.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const auto i = static_cast<std::size_t>(I[m]), j = static_cast<std::size_t>(J[m]);
    const double ai = a[i], aj = a[j];
    const double dx = s.dx[m], dy = s.dy[m];
    const double reach = ai + aj;  // auxiliary circles: radius a (paper section 2)
    const double near = touching[m] != 0 ? kTrack : kCheck;
    const double ellipses = dx * dx + dy * dy < reach * reach ? near : kAuxApart;
    const double disks = (ai == b[i] ? 1.0 : 0.0) * (aj == b[j] ? 1.0 : 0.0);  // (no &&: vectorises)
    s.kind[m] = disks > 0.0 ? kDiskPair : ellipses;
    s.touch[m] = 0;
    s.overlap[m] = 0.0;
    s.nx[m] = 1.0;
    s.ny[m] = 0.0;
    s.ax[m] = s.ay[m] = s.bx[m] = s.by[m] = 0.0;
  }
}

// The paper's two steps for assemblies with ovals (section 2): auxiliary
// circles first; the exact ellipse test only for pairs whose auxiliary
// circles touch. Disk pairs keep the closed form.
void ellipse_geometry(const Particles& p, ContactPairs& pairs, std::size_t begin, std::size_t n,
                      PairScratch& s) {
  classify_pairs(p, pairs, begin, n, s);
  int tracked = 0, checked = 0, searched = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const double kind = s.kind[m];
    if (kind == kTrack) s.tracked[tracked++] = static_cast<Index>(m);
    else if (kind == kCheck) s.checked[checked++] = static_cast<Index>(m);
    else if (kind == kDiskPair) {
      const std::size_t k = begin + m;
      const double ai = p.semi_major[static_cast<std::size_t>(pairs.i[k])];
      const double aj = p.semi_major[static_cast<std::size_t>(pairs.j[k])];
      ContactGeometry g;
      if (collide_disk_disk(s.dx[m], s.dy[m], ai, aj, g)) store_geometry(s, m, g, true);
    }
  }

  track_touching(p, pairs, begin, tracked, s);
  for (int q = 0; q < tracked; ++q) {
    const Index m = s.tracked[q];
    if (std::isnan(s.tracked_gap[q])) {
      s.searched[searched++] = m;
      continue;
    }
    pairs.warm[begin + static_cast<std::size_t>(m)] = {s.warm[0][q], s.warm[1][q], s.warm[2][q],
                                                       s.warm[3][q], s.warm[4][q]};
    if (s.tracked_gap[q] <= 0.0)
      store_geometry(s, static_cast<std::size_t>(m),
                     {s.geometry[1][q], s.geometry[2][q], s.geometry[0][q], s.geometry[3][q],
                      s.geometry[4][q], s.geometry[5][q], s.geometry[6][q]},
                     true);
  }

  gap_along_warm_axis(p, pairs, begin, checked, s);
  for (int q = 0; q < checked; ++q)
    if (!(s.gap[q] > 0.0)) s.searched[searched++] = s.checked[q];

  // What neither settled: the full search, one pair at a time.
  for (int q = 0; q < searched; ++q) {
    const auto m = static_cast<std::size_t>(s.searched[q]);
    const std::size_t k = begin + m;
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    const EllipsePose pi{p.m11[i], p.m12[i], p.m22[i], p.cos_t[i], p.sin_t[i]};
    const EllipsePose pj{p.m11[j], p.m12[j], p.m22[j], p.cos_t[j], p.sin_t[j]};
    ContactGeometry g;
    if (collide_ellipse_ellipse(s.dx[m], s.dy[m], pi, pj, pairs.warm[k], !pairs.touching[k], g))
      store_geometry(s, m, g, true);
  }
}

// The contact law for every pair of the block (paper Fig. 3), into the
// pairs' force slots; the history of pairs that are not in contact is
// dropped, a new contact starts unloaded.
OVALDEM_SIMD_CLONES
void contact_law_block(const Particles& p, ContactPairs& pairs, PairForces& out,
                       const ContactLaw& law, double dt, std::size_t begin, std::size_t n,
                       const PairScratch& s) {
  const Index* I = pairs.i.data() + begin;
  const Index* J = pairs.j.data() + begin;
  double* spring = pairs.spring.data() + begin;
  std::int32_t* touching = pairs.touching.data() + begin;
  BodyForce* body = out.data() + 2 * begin;
  const double *vx = p.vx.data(), *vy = p.vy.data(), *w = p.omega.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const Index i = I[m], j = J[m];
    const bool touch = s.touch[m] != 0;
    const ContactGeometry g{s.nx[m], s.ny[m], s.overlap[m], s.ax[m], s.ay[m], s.bx[m], s.by[m]};
    const ContactKinematics k = kinematics(g, vx[i], vy[i], w[i], vx[j], vy[j], w[j]);
    double elongation = touching[m] ? spring[m] : 0.0;  // a new contact starts unloaded
    const ContactForce law_force =
        contact_force(law, g.overlap, k.approach_rate, k.slip_rate, dt, elongation);
    const ContactForce f{touch ? law_force.normal : 0.0, touch ? law_force.tangential : 0.0};
    const Force2 F = force_on_first(g, f);
    body[2 * m] = {F.x, F.y, g.ax * F.y - g.ay * F.x};
    body[2 * m + 1] = {-F.x, -F.y, -(g.bx * F.y - g.by * F.x)};
    spring[m] = touch ? elongation : 0.0;  // contact opened: its history is dropped
    touching[m] = touch ? 1 : 0;
  }
}

// The deepest overlap of the block (zero where apart). A loop of its own:
// a max reduction in the law's loop keeps GCC 12 from vectorising that.
OVALDEM_SIMD_CLONES
double deepest_overlap(std::size_t n, const PairScratch& s) {
  double deepest = 0.0;
#pragma omp simd reduction(max : deepest)
  for (std::size_t m = 0; m < n; ++m) deepest = std::max(deepest, s.overlap[m]);
  return deepest;
}

}  // namespace

void pair_forces_block(const PairForceJob& job, std::size_t begin, std::size_t end,
                       PairScratch& s, PairBlockResult& result) {
  const Particles& p = job.particles;
  const std::size_t n = end - begin;
  offsets(p, job.pairs, begin, n, s);
  if (job.disks_only) disk_geometry(p, job.pairs, begin, n, s);
  else ellipse_geometry(p, job.pairs, begin, n, s);

  result = PairBlockResult{};
  contact_law_block(p, job.pairs, job.forces, job.law, job.dt, begin, n, s);
  if (deepest_overlap(n, s) > job.overlap_limit) {  // the run stops: name the first such pair
    for (std::size_t m = 0; m < n; ++m)
      if (s.touch[m] && s.overlap[m] > job.overlap_limit) {
        result.runaway = static_cast<std::int64_t>(begin + m);
        result.runaway_overlap = s.overlap[m];
        return;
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
    const double Fx = job.forces[2 * k].fx, Fy = job.forces[2 * k].fy;
    sxx += Fx * s.dx[m];
    syy += Fy * s.dy[m];
    sxy += Fx * s.dy[m];
    syx += Fy * s.dx[m];
  }
  result.stress = {sxx, syy, sxy, syx};
}

}  // namespace ovaldem
