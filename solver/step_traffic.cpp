// SPDX-License-Identifier: MIT
#include "solver/step_traffic.hpp"

#include "solver/pair_sums.hpp"

namespace ovaldem::solver {

namespace {

// Bytes of one entry of an array.
template <class V>
double entry(const V& v) {
  return static_cast<double>(sizeof(v[0]));
}

// Counts what a phase streams: per element or per pair, read, written, or
// read and written.
class Tally {
 public:
  Tally(double pairs_per_element) : per_pair_(pairs_per_element) {}
  void read(double bytes) { t_.read += bytes; }
  void write(double bytes) { t_.written += bytes; }
  void update(double bytes) { read(bytes), write(bytes); }
  void allocate_write(double bytes) { read(bytes), write(bytes); }  // write-only: fetched first
  double per_pair(double bytes) const { return per_pair_ * bytes; }
  PhaseTraffic result(double scale = 1.0) const { return {t_.read * scale, t_.written * scale}; }

 private:
  double per_pair_;
  PhaseTraffic t_;
};

}  // namespace

StepTraffic step_traffic(const World& world, double steps_per_rebuild) {
  const Particles& p = world.particles();
  const ContactPairs& q = world.neighbors().pairs();
  const PairForces& f = world.pair_forces();
  const double n = static_cast<double>(p.size());
  const double per_pair = static_cast<double>(q.size()) / n;
  const bool ovals = !p.all_disks();
  const int plates = world.bottom().active + world.top().active;
  StepTraffic t;

  {  // pair_forces_block: offsets, geometry, law
    Tally s(per_pair);
    s.read(s.per_pair(entry(q.i) + entry(q.j) + entry(q.wrap)));
    s.update(s.per_pair(entry(q.spring) + entry(q.touching)));
    s.allocate_write(s.per_pair(entry(f.fx) + entry(f.fy) + 2.0 * entry(f.torque)));  // torques of both bodies
    s.read(entry(p.x) + entry(p.y) + entry(p.semi_major) + entry(p.vx) + entry(p.vy) + entry(p.omega));
    if (q.keeps_warm) {
      s.read(entry(p.semi_minor) + entry(p.m11) + entry(p.m12) + entry(p.m22));
      s.update(s.per_pair(entry(q.warm_nx) + entry(q.warm_ny) + entry(q.warm_inv_sa) + entry(q.warm_inv_sb) +
                          entry(q.warm_inv_g2)));
    }
    t.pairs = s.result();
  }
  {  // World::element_block, run while the pair blocks it reads are still in
     // cache: their forces, and what they gathered of its elements, count
     // in the pair phase only
    Tally s(per_pair);
    s.read(world.pair_sums().slot_bytes_per_element());
    s.read(entry(p.layer) + plates * entry(world.bottom().touching));
    // leapfrog_block (the forces from the block's scratch)
    s.read(entry(p.inv_mass) + entry(p.inv_inertia));
    s.write(entry(p.x) + entry(p.y) + entry(p.vx) + entry(p.vy) + entry(p.omega));
    s.update(entry(p.theta));
    const float* built = world.neighbors().built_x();
    s.read(2.0 * sizeof(*built));  // the positions of the last build
    if (ovals) {
      s.read(sizeof(*built));  // and its angles
      s.update(entry(p.cos_t) + entry(p.sin_t));
      s.write(entry(p.m11) + entry(p.m12) + entry(p.m22));
    }
    t.elements = s.result();
  }
  {  // NeighborList::rebuild, per rebuild, then per step
    Tally s(per_pair);
    s.update(entry(p.x) + entry(p.image));  // wrapped into the cell
    s.read(entry(p.y) + entry(p.semi_major) + entry(p.semi_minor) + entry(p.id));
    if (ovals) s.read(entry(p.m11) + entry(p.m12) + entry(p.m22));
    s.allocate_write(3.0 * sizeof(*world.neighbors().built_x()) + 2.0 * sizeof(std::int32_t));  // built pose, cells
    s.read(s.per_pair(entry(q.touching)));                                                      // the history kept
    s.allocate_write(s.per_pair(entry(q.i) + entry(q.j) + entry(q.wrap) + entry(q.spring) + entry(q.touching) +
                                (q.keeps_warm ? 5.0 * entry(q.warm_nx) : 0.0)));
    s.allocate_write(world.pair_sums().slot_bytes_per_element());  // then World indexes the sums
    double arrays = 0.0;                                           // one rebuild in kReorderEvery re-sorts them all
    p.for_each_array([&arrays](const auto& v) { arrays += entry(v); });
    s.update(arrays / static_cast<double>(kReorderEvery));
    t.rebuild = s.result(1.0 / steps_per_rebuild);
  }
  return t;
}

}  // namespace ovaldem::solver
