// SPDX-License-Identifier: MIT
#include "solver/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "solver/collide.hpp"
#include "solver/contact_kinematics.hpp"
#include "solver/leapfrog.hpp"
#include "solver/spatial_order.hpp"
#include "solver/stability.hpp"
#include "solver/step_schedule.hpp"

namespace ovaldem::solver {

namespace {

// Steps between two in which thread 0 times its pair and element blocks
// (the split of the step's time between the two phases).
constexpr long kSplitEvery = 16;

// Asks for a block's result for writing before the block runs (the block
// fills a copy of its own and stores it at its end). The main thread reads
// every block's result after the step (sum_pair_blocks,
// sum_element_blocks), so at the next step the other threads' result lines
// are shared with it, and a first store to one waited for that copy to be
// invalidated with the kernels' stores queued behind it: at 10^5 elements
// the second thread ran its blocks 10% slower than the first
// (docs/PERFORMANCE.md).
template <class Result>
void claim_for_writing(Result& result) {
  const char* bytes = reinterpret_cast<const char*>(&result);
  for (std::size_t offset = 0; offset < sizeof(Result); offset += 64) __builtin_prefetch(bytes + offset, 1);
  __builtin_prefetch(bytes + sizeof(Result) - 1, 1);
}

int blocks_of(std::size_t count, std::size_t block) { return static_cast<int>((count + block - 1) / block); }

// The guard of WorldParams::max_overlap_ratio fired: say which contact and
// why (b < 0: element a against a plate).
[[noreturn]] void invalid_geometry(double overlap, double depth, double ratio, std::int32_t a, std::int32_t b) {
  std::ostringstream msg;
  msg.precision(4);
  const std::string pair = b >= 0 ? "elements " + std::to_string(a) + " and " + std::to_string(b)
                                  : "element " + std::to_string(a) + " and a plate";
  if (depth <= 0.0) {
    msg << "contact geometry not found: the common-normal search between " << pair << " did not converge (overlap "
        << overlap << " m)";
  } else {
    msg << "contact geometry no longer valid: the overlap " << overlap << " m between " << pair << " is "
        << overlap / depth << " of the depth " << depth << " m at which "
        << (b >= 0 ? "their contact geometry fails" : "its centre reaches the plate") << " (limit " << ratio
        << ", guard.max_overlap_ratio)";
  }
  throw NumericalBlowup(msg.str());
}

}  // namespace

World::World(const WorldParams& params, Particles particles)
    : params_(params),
      law_(params.contact),
      wall_law_(params.wall),
      p_(std::move(particles)),
      neighbors_(params.skin, params.width) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(std::isfinite(params.thickness) && params.thickness > 0.0, "thickness must be > 0 m");
  require(std::isfinite(params.density) && params.density > 0.0, "density must be > 0 kg/m^3");
  require(std::isfinite(params.dt) && params.dt > 0.0, "time step dt must be > 0 s");
  require(params.max_overlap_ratio > 0.0 && params.max_overlap_ratio <= 1.0, "max_overlap_ratio must lie in (0, 1]");
  require(p_.size() > 0, "the world has no particles");

  critical_dt_ = critical_time_step(p_, params.contact, params.wall);
  if (params.dt > critical_dt_) {
    std::ostringstream msg;
    msg << "time step dt = " << params.dt << " s exceeds the critical step " << critical_dt_ << " s (stiffness "
        << std::max({params.contact.kn, params.contact.kt, params.wall.kn, params.wall.kt}) << " N/m, smallest mass "
        << *std::min_element(p_.mass.begin(), p_.mass.end()) << " kg)";
    throw std::invalid_argument(msg.str());
  }
  shapes_ = p_.shapes();
  for (Plate* plate : {&bottom_, &top_}) {
    plate->spring.assign(p_.size(), 0.0);
    plate->touching.assign(p_.size(), 0);
    plate->rolling.assign(wall_law_.rolling.on() ? p_.size() : 0, 0.0);
  }
  neighbors_.keep_rolling(law_.rolling.on());
  index_ids();
}

void World::index_ids() {
  const std::size_t n = p_.size();
  slot_of_id_.assign(n, -1);
  for (std::size_t s = 0; s < n; ++s) {
    const std::int32_t id = p_.id[s];
    if (id < 0 || static_cast<std::size_t>(id) >= n || slot_of_id_[static_cast<std::size_t>(id)] != -1)
      throw std::invalid_argument("element ids must be 0 .. N-1, each once");
    slot_of_id_[static_cast<std::size_t>(id)] = static_cast<std::int32_t>(s);
  }
}

World::PhaseTimes World::phase_times() const {
  // The pair and the element blocks run interleaved: their wall time is
  // split as thread 0 spent it in each kind.
  PhaseTimes t = phase_times_;
  const double spent = split_.pairs + split_.elements;
  t.pairs = spent > 0.0 ? t.elements * split_.pairs / spent : 0.0;
  t.elements -= t.pairs;
  return t;
}

void World::set_threads(int threads) { schedule_->set_threads(threads); }
int World::threads() const { return schedule_->threads(); }
const PairSums& World::pair_sums() const { return schedule_->sums; }

void World::set_damping(double per_second) {
  if (!(per_second >= 0.0) || !std::isfinite(per_second))
    throw std::invalid_argument("damping must be a finite rate >= 0 1/s");
  damping_ = per_second;
}

void World::set_contact(const ContactParams& contact) {
  const ContactLaw law(contact);
  check_time_step(contact, params_.wall);
  if (law.rolling.on() != law_.rolling.on()) neighbors_.keep_rolling(law.rolling.on());
  law_ = law;
  params_.contact = contact;
}

void World::set_wall(const ContactParams& wall) {
  const ContactLaw law(wall);
  check_time_step(params_.contact, wall);
  if (law.rolling.on() != wall_law_.rolling.on())
    for (Plate* plate : {&bottom_, &top_}) plate->rolling.assign(law.rolling.on() ? p_.size() : 0, 0.0);
  wall_law_ = law;
  params_.wall = wall;
}

void World::check_time_step(const ContactParams& contact, const ContactParams& wall) {
  const double critical = critical_time_step(p_, contact, wall);
  if (params_.dt > critical) {
    std::ostringstream msg;
    msg << "time step dt = " << params_.dt << " s exceeds the critical step " << critical
        << " s of the new contact law";
    throw std::invalid_argument(msg.str());
  }
  critical_dt_ = critical;
}

void World::step(const StepRequest& request) {
  request_ = request;
  // Each phase's wall time, when timing is on: the time since the last lap.
  using Clock = std::chrono::steady_clock;
  Clock::time_point mark = timing_ ? Clock::now() : Clock::time_point{};
  auto lap = [&](double& seconds) {
    if (!timing_) return;
    const Clock::time_point now = Clock::now();
    seconds += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  // Broad phase.
  if (rebuild_due_ || (edited_ && neighbors_.stale(p_))) rebuild_neighbors();
  edited_ = false;
  lap(phase_times_.rebuild);
  // The Love-Weber volume at the positions the forces are taken at.
  const double volume = request_.stress ? params_.width * stress_height() * params_.thickness : 0.0;

  forces_and_motion();  // per pair: contact forces; per element: their sums, plates, integration

  if (request_.stress) {
    const auto& s = stress_sum_;
    stress_ = {-s[0] / volume, -s[1] / volume, -0.5 * (s[2] + s[3]) / volume};
  }
  request_ = {};
  const double area = params_.width * params_.thickness;
  if (bottom_.active) bottom_.advance(-1, params_.dt, area);
  if (top_.active) top_.advance(+1, params_.dt, area);
  lap(phase_times_.elements);
  phase_times_.steps += timing_ ? 1 : 0;
  time_ += params_.dt;
  ++steps_;
}

void World::rebuild_neighbors() {
  std::vector<std::int32_t> order;
  const bool reorder = neighbors_.rebuild_count() % kReorderEvery == 0;
  neighbors_.rebuild(p_, *schedule_->pool, reorder ? &order : nullptr);
  if (reorder) {
    for (Plate* plate : {&bottom_, &top_}) {
      apply_order(plate->spring, order);
      apply_order(plate->touching, order);
      if (!plate->rolling.empty()) apply_order(plate->rolling, order);
    }
    index_ids();
  }
  rebuild_due_ = false;
  schedule_->sums_indexed = false;
}

void World::forces_and_motion() {
  StepSchedule& run = *schedule_;
  ContactPairs& pairs = neighbors_.pairs();
  const std::size_t m = pairs.size(), n = p_.size();
  pair_forces_.resize(m);
  run.pair_blocks.resize(static_cast<std::size_t>(blocks_of(m, kPairBlock)));
  run.element_blocks.resize(static_cast<std::size_t>(blocks_of(n, kElementBlock)));
  if (request_.net_forces)
    for (std::vector<double>* v : {&net_forces_.fx, &net_forces_.fy, &net_forces_.torque}) v->assign(n, 0.0);
  if (!run.sums_indexed) {
    run.sums.index(pairs, n, *run.pool);
    run.sums_indexed = true;
    run.order.clear();
  }
  const int threads = run.threads();
  if (run.order.size() != static_cast<std::size_t>(threads)) run.plan();
  for (StepSchedule::Progress& p : run.progress) p.done.store(0, std::memory_order_relaxed);
  const PairForceJob job{
      p_,      pairs,           pair_forces_,   law_, params_.dt, params_.width, params_.max_overlap_ratio,
      shapes_, request_.stress, request_.energy};
  run.pool->for_blocks(threads, [&](int t, int) { run_share(job, t); });
  sum_pair_blocks();
  sum_element_blocks();
}

// Thread t's pair blocks in order, each element block of its own as soon as
// the pairs it needs are done (while their forces are still in cache), and
// last those that wait for another thread's pairs. Every block writes its
// own slots, so the order changes no bit of the result.
void World::run_share(const PairForceJob& job, int t) {
  StepSchedule& run = *schedule_;
  const int threads = run.threads();
  const long pair_blocks = static_cast<long>(run.pair_blocks.size());
  const auto begin = static_cast<std::int32_t>(pair_blocks * t / threads);
  const auto end = static_cast<std::int32_t>(pair_blocks * (t + 1) / threads);
  ThreadScratch& scratch = run.scratch[static_cast<std::size_t>(t)];
  const std::vector<std::int32_t>& order = run.order[static_cast<std::size_t>(t)];
  std::vector<std::int32_t>& waiting = scratch.waiting;
  waiting.clear();
  using Clock = std::chrono::steady_clock;
  // (Sampled: a clock per block would cost 5% of a step at 10^3 elements.)
  const bool timed = timing_ && t == 0 && steps_ % kSplitEvery == 0;
  auto timed_run = [&](double& seconds, auto&& body) {
    if (!timed) return body();
    const Clock::time_point start = Clock::now();
    body();
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto elements = [&](std::int32_t b) {
    timed_run(split_.elements, [&] {
      const std::size_t first = static_cast<std::size_t>(b) * kElementBlock;
      ElementBlockResult& out = run.element_blocks[static_cast<std::size_t>(b)];
      claim_for_writing(out);
      ElementBlockResult result;
      element_block(first, std::min(p_.size(), first + kElementBlock), result, scratch);
      out = result;
    });
  };
  std::size_t next = 0;
  for (std::int32_t b = begin; b < end; ++b) {
    timed_run(split_.pairs, [&] {
      const std::size_t first = static_cast<std::size_t>(b) * kPairBlock;
      PairBlockResult& out = run.pair_blocks[static_cast<std::size_t>(b)];
      claim_for_writing(out);
      PairBlockResult result;
      pair_forces_block(job, first, std::min(job.pairs.size(), first + kPairBlock), scratch.pairs, result);
      out = result;
    });
    run.progress[static_cast<std::size_t>(t)].done.store(b + 1 - begin, std::memory_order_release);
    for (; next < order.size() && run.sums.needs(static_cast<std::size_t>(order[next])).last <= b; ++next) {
      const PairBlockRange& need = run.sums.needs(static_cast<std::size_t>(order[next]));
      if (need.first >= begin)
        elements(order[next]);
      else
        waiting.push_back(order[next]);
    }
  }
  waiting.insert(waiting.end(), order.begin() + static_cast<std::ptrdiff_t>(next), order.end());
  for (std::int32_t b : waiting) {
    while (!run.pairs_done(run.sums.needs(static_cast<std::size_t>(b)))) std::this_thread::yield();
    elements(b);
  }
}

void World::sum_pair_blocks() {
  const ContactPairs& pairs = neighbors_.pairs();
  std::array<double, 4> sum{};
  double elastic = 0.0, rolling = 0.0, overlaps = 0.0, depth_ratio = 0.0;
  int contacts = 0;
  for (const PairBlockResult& r : schedule_->pair_blocks) {  // in block order
    if (r.runaway >= 0) {
      const auto k = static_cast<std::size_t>(r.runaway);
      invalid_geometry(r.runaway_overlap, r.runaway_depth, params_.max_overlap_ratio,
                       p_.id[static_cast<std::size_t>(pairs.i[k])], p_.id[static_cast<std::size_t>(pairs.j[k])]);
    }
    for (std::size_t c = 0; c < 4; ++c) sum[c] += r.stress[c];
    ledger_.dissipated += r.dissipated;
    elastic += r.elastic;
    rolling += r.rolling_energy;
    overlaps += r.overlap_sum;
    contacts += r.contacts;
    depth_ratio = std::max(depth_ratio, r.depth_ratio);
  }
  stress_sum_ = sum;
  if (request_.energy) {
    energy_ = EnergyState{0.0, elastic, rolling, 0.0};
    energy_contacts_ = contacts;
    overlap_sum_ = overlaps;
    depth_ratio_ = depth_ratio;
  }
}

void World::sum_element_blocks() {
  // Sums over the blocks, in block order.
  ElementBlockResult total{};
  for (const ElementBlockResult& r : schedule_->element_blocks) {
    if (r.runaway >= 0 && total.runaway < 0) {
      total.runaway = r.runaway;
      total.runaway_overlap = r.runaway_overlap;
      total.runaway_depth = r.runaway_depth;
    }
    for (int s = 0; s < 2; ++s) {
      total.plate_fx[s] += r.plate_fx[s];
      total.plate_fy[s] += r.plate_fy[s];
      total.plate_contacts[s] += r.plate_contacts[s];
      total.layer_fx[s] += r.layer_fx[s];
      total.layer_fy[s] += r.layer_fy[s];
    }
    for (std::size_t c = 0; c < 4; ++c) total.stress[c] += r.stress[c];
    total.checksum += r.checksum;
    total.moved = total.moved || r.moved;
    total.dissipated += r.dissipated;
    total.energy.kinetic += r.energy.kinetic;
    total.energy.elastic += r.energy.elastic;
    total.energy.rolling += r.energy.rolling;
    total.energy.potential += r.energy.potential;
    total.depth_ratio = std::max(total.depth_ratio, r.depth_ratio);
  }
  if (total.runaway >= 0)
    invalid_geometry(total.runaway_overlap, total.runaway_depth, params_.max_overlap_ratio,
                     p_.id[static_cast<std::size_t>(total.runaway)], -1);
  ledger_.dissipated += total.dissipated;
  if (request_.energy) {
    energy_.kinetic = total.energy.kinetic;
    energy_.elastic += total.energy.elastic;
    energy_.rolling += total.energy.rolling;
    energy_.potential = total.energy.potential;
    depth_ratio_ = std::max(depth_ratio_, total.depth_ratio);
  }
  Plate* plates[2] = {&bottom_, &top_};
  for (int s = 0; s < 2; ++s) {
    Plate& plate = *plates[s];
    if (plate.active) {
      plate.fx = total.plate_fx[s];
      plate.fy = total.plate_fy[s];
      plate.contacts = total.plate_contacts[s];
    }
    plate.layer_fx = total.layer_fx[s];
    plate.layer_fy = total.layer_fy[s];
    // The drive moves the plate and its layer at (vx, vy) this step against
    // the contact forces on them (energy.hpp): on the plate line, the
    // reactions of its contacts; on the layer, its elements' pair and plate
    // forces (the layer's own plate contacts cancel between the two).
    ledger_.plate_work -=
        ((total.plate_fx[s] + plate.layer_fx) * plate.vx + (total.plate_fy[s] + plate.layer_fy) * plate.vy) *
        params_.dt;
  }
  for (std::size_t c = 0; c < 4; ++c) stress_sum_[c] += total.stress[c];
  if (!std::isfinite(total.checksum)) {
    std::ostringstream msg;
    msg << "numerical blow-up at step " << steps_ << ": a position or velocity is not finite";
    throw NumericalBlowup(msg.str());
  }
  rebuild_due_ = total.moved;
}

void World::element_block(std::size_t begin, std::size_t end, ElementBlockResult& r, ThreadScratch& thread) {
  LeapfrogScratch& scratch = thread.elements;
  r = ElementBlockResult{};
  const std::uint8_t* layer = p_.layer.data();
  const Plate* plates[3] = {nullptr, &bottom_, &top_};  // by Layer
  schedule_->sums.sum(begin / kElementBlock, end - begin, pair_forces_, scratch.fx, scratch.fy, scratch.torque);
  for (std::size_t i = begin; i < end; ++i) {
    const std::size_t m = i - begin;
    double& fx = scratch.fx[m];
    double& fy = scratch.fy[m];
    double& torque = scratch.torque[m];
    for_plates_in_reach(i, [&](int side, bool near) {
      Plate& plate = side < 0 ? bottom_ : top_;
      const bool rolls = !plate.rolling.empty();
      double spring = plate.touching[i] ? plate.spring[i] : 0.0;  // a new contact starts unloaded
      double rolling = rolls && plate.touching[i] ? plate.rolling[i] : 0.0;
      const bool touch = plate_contact(plate, side, i, near, request_, spring, rolling, fx, fy, torque, r, nullptr);
      plate.touching[i] = touch ? 1 : 0;
      plate.spring[i] = touch ? spring : 0.0;  // a contact that opens drops its history
      if (rolls) plate.rolling[i] = touch ? rolling : 0.0;
    });
    if (request_.net_forces) {
      net_forces_.fx[i] = fx;
      net_forces_.fy[i] = fy;
      net_forces_.torque[i] = torque;
    }
    if (layer[i] == kFree) {
      scratch.glued[m] = 0.0;
      scratch.plate_vx[m] = scratch.plate_vy[m] = 0.0;
      continue;
    }
    // Glued: moves with its plate; its load is the plate's (Plate::layer_fx).
    const int s = layer[i] == kTopLayer ? 1 : 0;
    r.layer_fx[s] += fx;
    r.layer_fy[s] += fy;
    scratch.glued[m] = 1.0;
    scratch.plate_vx[m] = plates[layer[i]]->vx;
    scratch.plate_vy[m] = plates[layer[i]]->vy;
  }
  if (request_.energy) {  // before the leapfrog: positions and velocities of step n - 1/2
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t m = i - begin;
      thread.vx[m] = p_.vx[i];
      thread.vy[m] = p_.vy[i];
      thread.omega[m] = p_.omega[i];
      if (layer[i] != kFree) continue;
      const double x = p_.x[i] + p_.image[i] * params_.width;
      r.energy.potential -= p_.mass[i] * (params_.gravity_x * x + params_.gravity_y * p_.y[i]);
    }
  }
  const LeapfrogJob job{p_,
                        neighbors_.built_x(),
                        neighbors_.built_y(),
                        neighbors_.built_theta(),
                        neighbors_.moved_check() * neighbors_.moved_check(),
                        neighbors_.turn_check(),
                        params_.dt,
                        params_.gravity_x,
                        params_.gravity_y,
                        damping_,
                        shapes_ != Particles::Shapes::kDisks};
  const LeapfrogResult moved = leapfrog_block(job, begin, end, scratch);
  r.checksum = moved.checksum;
  r.moved = moved.moved;
  if (request_.energy) r.energy.kinetic = kinetic_at_step(begin, end, thread);
}

double World::kinetic_at_step(std::size_t begin, std::size_t end, const ThreadScratch& before) const {
  double kinetic = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    if (p_.layer[i] != kFree) continue;
    const std::size_t m = i - begin;
    kinetic += 0.5 * (p_.mass[i] * (before.vx[m] * p_.vx[i] + before.vy[m] * p_.vy[i]) +
                      p_.inertia[i] * before.omega[m] * p_.omega[i]);
  }
  return kinetic;
}

template <class Visit>
void World::for_plates_in_reach(std::size_t i, Visit&& visit) const {
  // The support half-height sqrt(m22) never exceeds the semi-major axis:
  // an element farther than that from a plate does not touch it.
  // (Most elements are far from both and were not touching: no call.)
  const double reach = p_.semi_major[i] * (1.0 + 1e-9);
  const bool near_bottom = p_.y[i] - bottom_.y < reach, near_top = top_.y - p_.y[i] < reach;
  if (bottom_.active && (near_bottom || bottom_.touching[i])) visit(-1, near_bottom);
  if (top_.active && (near_top || top_.touching[i])) visit(+1, near_top);
}

bool World::plate_contact(const Plate& plate, int side, std::size_t i, bool near, const StepRequest& request,
                          double& spring, double& rolling, double& fx, double& fy, double& torque,
                          ElementBlockResult& r, PlateContact* record) const {
  const int s = side > 0 ? 1 : 0;
  const double height = plate.y - p_.y[i];
  ContactGeometry g;
  if (!near || !collide_ellipse_line(p_.m12[i], p_.m22[i], height, side, g)) return false;
  if (g.overlap > params_.max_overlap_ratio * g.depth_limit && r.runaway < 0) {
    r.runaway = static_cast<std::int64_t>(i);
    r.runaway_overlap = g.overlap;
    r.runaway_depth = g.depth_limit;
  }
  const double spring_before = spring;
  ++r.plate_contacts[s];
  const ContactKinematics k = kinematics(g, p_.vx[i], p_.vy[i], p_.omega[i], plate.vx, plate.vy, 0.0);
  const ContactForce f = contact_force(wall_law_, g.overlap, k.approach_rate, k.slip_rate, params_.dt, spring);
  r.dissipated +=
      contact_losses(wall_law_, g.overlap, k.approach_rate, k.slip_rate, params_.dt, f, spring_before, spring);
  if (request.energy) {
    r.energy.elastic += 0.5 * (wall_law_.kn * g.overlap * g.overlap + wall_law_.kt * spring * spring);
    r.depth_ratio = std::max(r.depth_ratio, g.overlap / g.depth_limit);
  }
  const Force2 F = force_on_first(g, f);
  fx += F.x;
  fy += F.y;
  torque += g.ax * F.y - g.ay * F.x;
  double rolling_torque = 0.0;
  if (wall_law_.rolling.on()) {
    // Against a plate (which does not turn, and whose curvature is 0) the
    // element rolls at R* (0 - omega) with R* its own radius of curvature
    // at the contact (pair_forces.cpp: rolling_block).
    const double a = p_.semi_major[i], b = p_.semi_minor[i];
    const double r_eff = a == b ? a : ellipse_curvature_radius_cos(a, b, g.nx * p_.cos_t[i] + g.ny * p_.sin_t[i]);
    const double rate = -r_eff * p_.omega[i];
    const double before = rolling;
    const double force = rolling_force(wall_law_.rolling, f.normal, rate, params_.dt, rolling);
    r.dissipated.rolling += rolling_losses(wall_law_.rolling, rate, params_.dt, force, before, rolling).total();
    if (request.energy) {
      const double stored = rolling_energy(wall_law_.rolling, rolling);
      r.energy.elastic += stored;
      r.energy.rolling += stored;
    }
    torque += r_eff * force;
    rolling_torque = r_eff * force;
  }
  r.plate_fx[s] -= F.x;
  r.plate_fy[s] -= F.y;
  if (record) *record = {true, F.x, F.y, g.ax, g.ay, g.overlap, rolling_torque};
  if (request.stress && p_.layer[i] == kFree) {  // F (x) (contact point - centre)
    r.stress[0] += F.x * g.ax;
    r.stress[1] += F.y * g.ay;
    r.stress[2] += F.x * g.ay;
    r.stress[3] += F.y * g.ax;
  }
  return true;
}

World::Evaluation World::evaluate() const {
  Evaluation e;
  // The list as the next step finds it: rebuilt, where it may lack a
  // contact, on a copy (the world's elements keep their unwrapped positions
  // and order; the copies' slots are theirs).
  const bool stale = rebuild_due_ || (edited_ && neighbors_.stale(p_));
  std::optional<Particles> wrapped;
  if (stale) {
    NeighborList list = neighbors_;
    wrapped.emplace(p_);
    list.rebuild(*wrapped, *schedule_->pool);
    e.pairs = list.pairs();
  } else {
    e.pairs = neighbors_.pairs();  // a copy: the pair kernel writes each pair's history as it goes
  }
  const Particles& p = stale ? *wrapped : p_;
  const std::size_t m = e.pairs.size(), n = p.size();
  e.forces.resize(m);
  e.geometry.resize(m);
  e.plates.assign(2 * n, PlateContact{});
  const PairForceJob job{p,       e.pairs, e.forces, law_,       params_.dt, params_.width, params_.max_overlap_ratio,
                         shapes_, true,    false,    &e.geometry};
  std::vector<PairBlockResult> blocks(static_cast<std::size_t>(blocks_of(m, kPairBlock)));
  std::vector<PairScratch> scratch(static_cast<std::size_t>(threads()));
  schedule_->pool->for_blocks(static_cast<int>(blocks.size()), [&](int b, int t) {
    const std::size_t first = static_cast<std::size_t>(b) * kPairBlock;
    pair_forces_block(job, first, std::min(m, first + kPairBlock), scratch[static_cast<std::size_t>(t)],
                      blocks[static_cast<std::size_t>(b)]);
  });
  // The Love-Weber sums in the order a step takes them: the pair blocks',
  // then the plate contacts' of each element block.
  std::array<double, 4> sum{}, plates{};
  for (const PairBlockResult& r : blocks) {
    if (r.runaway >= 0) {
      const auto k = static_cast<std::size_t>(r.runaway);
      invalid_geometry(r.runaway_overlap, r.runaway_depth, params_.max_overlap_ratio,
                       p.id[static_cast<std::size_t>(e.pairs.i[k])], p.id[static_cast<std::size_t>(e.pairs.j[k])]);
    }
    for (std::size_t c = 0; c < 4; ++c) sum[c] += r.stress[c];
  }
  // (The plates read heights, velocities and layers alone, the same in a wrapped copy.)
  for (std::size_t begin = 0; begin < n; begin += kElementBlock) {
    ElementBlockResult r;
    for (std::size_t i = begin; i < std::min(n, begin + kElementBlock); ++i) {
      double fx = 0.0, fy = 0.0, torque = 0.0;
      for_plates_in_reach(i, [&](int side, bool near) {
        const Plate& plate = side < 0 ? bottom_ : top_;
        double spring = plate.touching[i] ? plate.spring[i] : 0.0;
        double rolling = !plate.rolling.empty() && plate.touching[i] ? plate.rolling[i] : 0.0;
        plate_contact(plate, side, i, near, {.stress = true}, spring, rolling, fx, fy, torque, r,
                      &e.plates[2 * i + (side < 0 ? 0 : 1)]);
      });
    }
    if (r.runaway >= 0)
      invalid_geometry(r.runaway_overlap, r.runaway_depth, params_.max_overlap_ratio,
                       p.id[static_cast<std::size_t>(r.runaway)], -1);
    for (std::size_t c = 0; c < 4; ++c) plates[c] += r.stress[c];
  }
  for (std::size_t c = 0; c < 4; ++c) sum[c] += plates[c];
  const double volume = params_.width * stress_height() * params_.thickness;
  e.stress = {-sum[0] / volume, -sum[1] / volume, -0.5 * (sum[2] + sum[3]) / volume};
  return e;
}

int World::glue_layer(Layer layer, double reach) {
  Plate& plate = layer == kTopLayer ? top_ : bottom_;
  const int side = layer == kTopLayer ? +1 : -1;
  int glued = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.layer[i] != kFree) continue;
    ContactGeometry g;
    if (!collide_ellipse_line(p_.m12[i], p_.m22[i], plate.y - p_.y[i] - side * reach, side, g)) continue;
    p_.layer[i] = layer;
    ++glued;
  }
  return glued;
}

double World::stress_height() const {
  // Between the plates; once boundary layers are glued, between the mean
  // heights of their centres (contacts inside a layer are not counted).
  double y_bottom = bottom_.y, y_top = top_.y, sum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p_.size(); ++i) {
    sum[p_.layer[i]] += p_.y[i];
    ++count[p_.layer[i]];
  }
  if (count[kBottomLayer] > 0) y_bottom = sum[kBottomLayer] / count[kBottomLayer];
  if (count[kTopLayer] > 0) y_top = sum[kTopLayer] / count[kTopLayer];
  return y_top - y_bottom;
}

int World::contact_count() const {
  int n = 0;
  for (std::uint8_t t : neighbors_.pairs().touching) n += t;
  return n;
}

std::size_t World::bytes() const {
  std::size_t total = 0;
  auto add = [&total](const auto& v) { total += v.capacity() * sizeof(v[0]); };
  p_.for_each_array(add);
  for (const Plate* plate : {&bottom_, &top_}) {
    add(plate->spring);
    add(plate->touching);
    add(plate->rolling);
  }
  add(slot_of_id_);
  add(pair_forces_.fx);
  add(pair_forces_.fy);
  add(pair_forces_.torque);
  total += schedule_->bytes();
  return total + neighbors_.bytes();
}

}  // namespace ovaldem::solver
