// SPDX-License-Identifier: MIT
#pragma once
// The contact network of a state: every contact with its forces, and each
// element's net contact force and Love-Weber stress. What force-chain
// figures, the stress colourings and the exports show.
//
// The forces are those at the state's own positions, the next step's, by
// World::evaluate: nothing moves and no contact's history changes (a state
// carries the forces of the step before its positions; a saved state
// carries none).
//
// Element stress (Love-Weber, compressive positive, as World::stress):
//   sigma_p = -(1 / (A_p t)) sum_c f_c (x) r_c
// over the element's contacts c, f_c the force on it, r_c the contact point
// minus its centre, A_p = pi a b its area and t the thickness. Summed with
// the weights A_p t over all elements this is the specimen's Love-Weber sum
// over the contacts, because the two bodies of a contact share its point.

#include <cstdint>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem::solver {

constexpr std::int32_t kBottomPlateId = -1, kTopPlateId = -2;

struct Contact {
  std::int32_t i = 0, j = 0;  // element ids; j a plate id for a plate contact
  // The contact point [m], in the frame of i's centre wrapped into [0, W)
  // (so a periodic contact's point may lie outside the cell).
  double x = 0.0, y = 0.0;
  // The centre of j's image near i [m] (a plate: the contact point).
  double jx = 0.0, jy = 0.0;
  double nx = 0.0, ny = 0.0;  // unit normal from i towards j
  double fn = 0.0;            // normal force, pushing the two apart [N]
  double ft = 0.0;            // tangential force on i along (-ny, nx) [N]
  double fx = 0.0, fy = 0.0;  // force on i [N]
  double overlap = 0.0;       // [m]
  double shift = 0.0;         // j's image minus j [m]: 0, or +-W for a periodic contact
  // The rolling resistance's torque on i [N m] (on j: the opposite;
  // rolling_law.hpp), 0 where the law has none.
  double rolling_torque = 0.0;
};

// The symmetric part of a 2D stress tensor [Pa], compressive positive.
struct Stress2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;
  double mean() const { return 0.5 * (xx + yy); }
  // The radius of Mohr's circle: the largest shear stress.
  double deviatoric() const;
};

struct ContactNetwork {
  std::vector<Contact> contacts;  // pairs in the neighbour list's order, then plates by element
  // Per element by id.
  std::vector<double> fx, fy;   // net contact force [N] (pairs and plates)
  std::vector<Stress2> stress;  // Love-Weber stress of the element
  std::vector<double> force;    // largest contact force |f| on the element [N]
  World::Stress specimen;       // World::stress of the same evaluation
  double thickness = 1.0;       // [m]
};

// Throws NumericalBlowup when the evaluation does.
ContactNetwork contact_network(const World& world);

}  // namespace ovaldem::solver
