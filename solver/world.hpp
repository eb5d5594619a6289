// SPDX-License-Identifier: MIT
#pragma once
// The DEM world: particles in a cell periodic in x between a bottom and a top
// plate, stepped by explicit central differences (leapfrog) with a fixed dt.
//
// A step reads as named phases:
//   broad phase (Verlet list, rebuilt when stale; the elements re-sorted in
//   space every few rebuilds) -> narrow phase + contact forces, per pair ->
//   per element: the sum of its pairs' forces, plate contacts, integrate ->
//   drive plates.
//
// Threads: the pair and the element phases run on a pool of T threads in
// blocks of a fixed size, interleaved: each thread does its share of the
// pair blocks in order and runs each of its element blocks as soon as the
// pair blocks it reads are done (by it or by another thread), so that their
// forces are still in cache. Every pair and element writes its own slot
// and the sums over blocks are taken in block order, so a state is
// bit-identical for every T and every order the blocks ran in
// (thread_pool.hpp). A rebuild's pair search runs on the T threads too,
// each over a contiguous range of elements, their lists joined in element
// order (neighbor_list.hpp).
//
// Elements are stored in the order of their place in space (slots), which
// changes as they move; their stable ids (Particles::id, 0..N-1) do not.
// Everything outside the world that follows an element (shear references,
// snapshots, files) goes by id: slot_of(id).

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "solver/contact_law.hpp"
#include "solver/energy.hpp"
#include "solver/neighbor_list.hpp"
#include "solver/pair_results.hpp"
#include "solver/particles.hpp"
#include "solver/plate.hpp"

namespace ovaldem::solver {

// What the step runs on (step_schedule.hpp), named only: its pool, scratch
// and sums are the solver's own.
struct StepSchedule;
struct ElementBlockResult;
struct ThreadScratch;
struct PairForceJob;
class PairSums;

// A World's step schedule, on the heap; a copied world gets a copy of its
// own (on a pool of as many threads).
class StepScheduleHandle {
 public:
  StepScheduleHandle();
  StepScheduleHandle(const StepScheduleHandle& other);
  StepScheduleHandle& operator=(const StepScheduleHandle& other);
  StepScheduleHandle(StepScheduleHandle&&) noexcept;
  StepScheduleHandle& operator=(StepScheduleHandle&&) noexcept;
  ~StepScheduleHandle();
  // (Scratch, not state: a const world's evaluation runs on it too.)
  StepSchedule& operator*() const { return *p_; }
  StepSchedule* operator->() const { return p_.get(); }

 private:
  std::unique_ptr<StepSchedule> p_;
};

// Neighbour-list rebuilds between two spatial re-sorts of the elements.
constexpr long kReorderEvery = 8;

struct WorldParams {
  double width = 0.08;      // periodic cell width [m] (paper: 8 cm)
  double thickness = 1.0;   // out-of-plane thickness t [m] (particles.hpp)
  double density = 2650.0;  // rho [kg/m^3] (Toyoura sand)
  double dt = 2.0e-6;       // time step [s] (Table 1)
  double gravity_x = 0.0;   // [m/s^2]
  double gravity_y = -9.81;
  double skin = 0.3e-3;   // Verlet skin [m] (0.1 mean diameter)
  ContactParams contact;  // particle-particle (Table 1)
  ContactParams wall;     // particle-plate (Table 1)
  // Geometry guard: a contact whose overlap passes this fraction of the
  // depth at which its geometry stops being valid (ContactGeometry::
  // depth_limit) stops the run, and so does a common-normal solve that did
  // not converge. At half that depth the normal is twice as sensitive to
  // the pose as at a grazing contact (g'' = overlap - (rho_a + rho_b)), and
  // the centres still lie apart along it by half their grazing distance.
  double max_overlap_ratio = 0.5;
};

// Thrown when the state stops making physical sense: a value not finite, a
// contact geometry no longer valid, energy from nowhere (shear_test.hpp).
struct NumericalBlowup : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a step computes beside the motion, asked for by the step that needs
// it (each costs time; a step asked for none keeps none of them).
struct StepRequest {
  bool stress = false;      // World::stress(): the Love-Weber stress of the step's contacts
  bool energy = false;      // World::energy(), energy_contacts(), mean_overlap()
  bool net_forces = false;  // net_forces(): the net force and torque on every element
};

class World {
 public:
  // Validates the parameters and the time step against the critical step of
  // the lightest particle (throws std::invalid_argument naming both).
  World(const WorldParams& params, Particles particles);

  // One time step; what it computes beside the motion is `request`'s.
  void step(const StepRequest& request = {});
  // Threads for the step (>= 1; the result does not depend on it).
  void set_threads(int threads);
  int threads() const;
  // Replace the particle-particle contact law (e.g. the deposition friction
  // of the preparation), or the particle-plate one; validated like the
  // constructor's. A law that starts resisting rolling starts every
  // contact's rolling spring unloaded; one that stops drops them.
  void set_contact(const ContactParams& contact);
  void set_wall(const ContactParams& wall);
  void set_gravity(double gx, double gy) {
    params_.gravity_x = gx;
    params_.gravity_y = gy;
  }
  // Viscous damping of the free elements' velocities, a = -c v [1/s]: a
  // numerical aid of the preparation (specimen.hpp), never of a test; 0 off.
  // Not part of the saved state: a run that saves states has it off.
  void set_damping(double per_second);
  double damping() const { return damping_; }
  void run(long steps) {
    for (long s = 0; s < steps; ++s) step();
  }

  // Mutable access may move elements: the next step checks the whole
  // neighbour list again (between steps the integrator keeps that check).
  Particles& particles() {
    edited_ = true;
    return p_;
  }
  const Particles& particles() const { return p_; }
  // The slot of the element with stable id `id`, and all of them by id.
  std::size_t slot_of(std::int32_t id) const {
    return static_cast<std::size_t>(slot_of_id_[static_cast<std::size_t>(id)]);
  }
  const std::vector<std::int32_t>& slots_by_id() const { return slot_of_id_; }
  Plate& bottom() { return bottom_; }
  Plate& top() { return top_; }
  const Plate& bottom() const { return bottom_; }
  const Plate& top() const { return top_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const PairSums& pair_sums() const;  // (pair_sums.hpp)
  // Wall time [s] of each phase of the steps taken while timing is on (the
  // benchmarks' breakdown, beside step_traffic.hpp's bytes); off, a step
  // reads no clock.
  struct PhaseTimes {
    double rebuild = 0.0, pairs = 0.0, elements = 0.0;
    long steps = 0;
  };
  void time_phases(bool on) {
    timing_ = on;
    phase_times_ = {};
    split_ = {};
  }
  PhaseTimes phase_times() const;
  // Bytes held for the elements, their pairs and the step's buffers.
  std::size_t bytes() const;
  const WorldParams& params() const { return params_; }
  // Whether a contact law (pairs' or plates') resists rolling (rolling_law.hpp).
  bool resists_rolling() const { return law_.rolling.on() || wall_law_.rolling.on(); }

  double time() const { return time_; }
  long step_count() const { return steps_; }
  double critical_dt() const { return critical_dt_; }

  // Number of particle-particle pairs in geometric contact at the last step.
  int contact_count() const;

  // Glue to the plate every free element within `reach` [m] of touching it
  // (the rough boundary). Returns how many were glued.
  int glue_layer(Layer layer, double reach);

  // Love-Weber mean stress over the specimen [Pa], compressive positive:
  // sigma = -(1 / (W H t)) sum_c f_c (x) l_c over the contacts of the last
  // step: particle pairs (f on the first body, l the branch vector to the
  // second) and plate contacts (l from the centre to the contact point).
  // With glued boundary layers the contacts inside a layer are left out and
  // H runs between the layers' mean centre heights (stress_height()).
  // Computed by a step with StepRequest::stress.
  struct Stress {
    double xx = 0.0, yy = 0.0, xy = 0.0;
  };
  const Stress& stress() const { return stress_; }
  double stress_height() const;

  // The energy (energy.hpp). The ledger adds up the plates' work and what
  // the contacts dissipate at every step, from the last reset on; the state
  // (kinetic, elastic, potential) is taken by a step with StepRequest::energy.
  const EnergyLedger& ledger() const { return ledger_; }
  void reset_ledger() { ledger_ = {}; }
  const EnergyState& energy() const { return energy_; }
  // Over the pairs in contact at the last step that asked for the energy:
  // their number and mean overlap [m].
  int energy_contacts() const { return energy_contacts_; }
  double mean_overlap() const { return energy_contacts_ > 0 ? overlap_sum_ / energy_contacts_ : 0.0; }
  // The largest overlap over its contact's depth limit, pairs and plates:
  // how near the geometry guard (WorldParams::max_overlap_ratio) came.
  double contact_depth_ratio() const { return depth_ratio_; }

  // A contact of an element with a plate.
  struct PlateContact {
    bool touching = false;
    double fx = 0.0, fy = 0.0;    // force on the element [N]
    double ax = 0.0, ay = 0.0;    // contact point minus the element's centre [m]
    double overlap = 0.0;         // [m]
    double rolling_torque = 0.0;  // of the rolling resistance, on the element [N m]
  };
  // The net force and torque on every element (by slot) of a step with
  // StepRequest::net_forces, its pairs' and plates' (gravity and damping
  // apart).
  struct NetForces {
    std::vector<double> fx, fy, torque;  // [N], [N m] per unit thickness
  };
  const NetForces& net_forces() const { return net_forces_; }
  // The forces of the last step, per pair of the neighbour list.
  const PairForces& pair_forces() const { return pair_forces_; }

  // The contacts at the present positions with the forces the next step
  // takes, every contact's geometry and the Love-Weber stress, with nothing
  // moved and no contact's history changed: what a snapshot reads
  // (contact_network.hpp), where a step's forces are those at the positions
  // before it. Where an element has moved beyond half the skin since the
  // list was built, the list may lack a contact: the evaluation's pairs are
  // then those of a list rebuilt at these positions (the world's is left for
  // the next step to rebuild).
  struct Evaluation {
    ContactPairs pairs;                // the pairs evaluated, by element slot
    PairGeometry geometry;             // per pair
    PairForces forces;                 // per pair
    std::vector<PlateContact> plates;  // per element slot: bottom 2 i, top 2 i + 1
    Stress stress;                     // as stress()
  };
  // It runs on the world's threads, as a step does: one world is evaluated
  // or stepped by one thread at a time.
  Evaluation evaluate() const;

 private:
  friend class StateCodec;  // state_io.cpp: reads and writes every member
  // Throws unless dt is below the critical step of these laws; keeps it.
  void check_time_step(const ContactParams& contact, const ContactParams& wall);
  void rebuild_neighbors();
  void forces_and_motion();
  void run_share(const PairForceJob& job, int thread);
  void sum_pair_blocks();
  void sum_element_blocks();
  void element_block(std::size_t begin, std::size_t end, ElementBlockResult& r, ThreadScratch& scratch);
  // The kinetic energy of the free elements of [begin, end) at this step,
  // from their velocities before (scratch) and after the leapfrog.
  double kinetic_at_step(std::size_t begin, std::size_t end, const ThreadScratch& scratch) const;
  // Calls visit(side, near) for each active plate element i may touch
  // (side -1: bottom, +1: top): within its reach (`near`), or touching it
  // at the last step.
  template <class Visit>
  void for_plates_in_reach(std::size_t i, Visit&& visit) const;
  // Element i against `plate` (side -1: bottom, +1: top), `near`: within
  // reach of it (else no contact, without a root). `spring` and `rolling`:
  // the contact's tangential and rolling springs, 0 for a new one, and
  // after this step. Its force is added to (fx, fy, torque) and to r, and
  // written to *record. Returns whether they touch.
  bool plate_contact(const Plate& plate, int side, std::size_t i, bool near, const StepRequest& request, double& spring,
                     double& rolling, double& fx, double& fy, double& torque, ElementBlockResult& r,
                     PlateContact* record) const;
  void index_ids();

  WorldParams params_;
  ContactLaw law_, wall_law_;
  Particles p_;
  NeighborList neighbors_;
  Plate bottom_, top_;
  Particles::Shapes shapes_;
  double critical_dt_;
  double time_ = 0.0;
  long steps_ = 0;
  StepRequest request_;  // the running step's (its phases read it); none between steps
  NetForces net_forces_;
  bool timing_ = false;
  PhaseTimes phase_times_;
  EnergyLedger ledger_;
  EnergyState energy_;
  int energy_contacts_ = 0;
  double overlap_sum_ = 0.0;
  double depth_ratio_ = 0.0;
  double damping_ = 0.0;
  std::array<double, 4> stress_sum_{};  // xx, yy, xy, yx sums of f (x) l
  Stress stress_;

  std::vector<std::int32_t> slot_of_id_;
  bool edited_ = true;        // particles may have been moved from outside
  bool rebuild_due_ = false;  // an element moved beyond half the skin
  PairForces pair_forces_;
  StepScheduleHandle schedule_;
  struct {
    double pairs = 0.0, elements = 0.0;  // thread 0's time in each kind of block (timing on, sampled)
  } split_;
};

}  // namespace ovaldem::solver
