#pragma once
// The DEM world: particles in a cell periodic in x between a bottom and a top
// plate, stepped by explicit central differences (leapfrog) with a fixed dt.
//
// A step reads as named phases (STYLE.md habit 5):
//   broad phase (Verlet list, rebuilt when stale) -> narrow phase + contact
//   forces -> plate contacts -> integrate -> drive plates.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "solver/contact_law.hpp"
#include "solver/neighbor_list.hpp"
#include "solver/particles.hpp"
#include "solver/plate.hpp"

namespace ovaldem {

struct WorldParams {
  double width = 0.08;        // periodic cell width [m] (paper: 8 cm)
  double thickness = 1.0;     // out-of-plane thickness t [m] (DESIGN.md)
  double density = 2650.0;    // rho [kg/m^3] (Toyoura sand)
  double dt = 2.0e-6;         // time step [s] (Table 1)
  double gravity_x = 0.0;     // [m/s^2]
  double gravity_y = -9.81;
  double skin = 0.3e-3;       // Verlet skin [m] (0.1 mean diameter)
  ContactParams contact;      // particle-particle (Table 1)
  ContactParams wall;         // particle-plate (Table 1)
  // Blow-up guard: a contact overlap beyond this fraction of the smallest
  // semi-minor axis stops the run.
  double max_overlap_fraction = 0.25;
};

// Thrown when the state stops making physical sense (NaN, runaway overlap).
struct NumericalBlowup : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class World {
 public:
  // Validates the parameters and the time step against the critical step of
  // the lightest particle (throws std::invalid_argument naming both).
  World(const WorldParams& params, Particles particles);

  void step();
  // Replace the particle-particle contact law (e.g. the deposition friction
  // of the preparation); validated like the constructor's.
  void set_contact(const ContactParams& contact);
  void run(long steps) { for (long s = 0; s < steps; ++s) step(); }

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  Plate& bottom() { return bottom_; }
  Plate& top() { return top_; }
  const Plate& bottom() const { return bottom_; }
  const Plate& top() const { return top_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const WorldParams& params() const { return params_; }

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
  // Computed when requested before a step.
  struct Stress {
    double xx = 0.0, yy = 0.0, xy = 0.0;
  };
  void request_stress() { stress_requested_ = true; }
  const Stress& stress() const { return stress_; }
  double stress_height() const;

 private:
  friend class StateCodec;  // state_io.cpp: reads and writes every member
  template <class Narrow>
  void pair_forces();
  void plate_forces(Plate& plate, int side);
  void integrate();
  void rotate_pose(std::size_t i, double turn);
  void drive_plate(Plate& plate, int side);

  WorldParams params_;
  ContactLaw law_, wall_law_;
  Particles p_;
  NeighborList neighbors_;
  Plate bottom_, top_;
  bool disks_only_;
  double critical_dt_;
  double overlap_limit_;
  double time_ = 0.0;
  long steps_ = 0;
  bool stress_requested_ = false;
  std::array<double, 4> stress_sum_{};  // xx, yy, xy, yx sums of f (x) l
  Stress stress_;
};

}  // namespace ovaldem
