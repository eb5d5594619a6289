// SPDX-License-Identifier: MIT
#pragma once
// What the pair kernel (pair_forces.hpp) gives per pair of a neighbour
// list: its forces, and on request its contact geometry. A step keeps the
// forces (World::pair_forces), an evaluation both (World::Evaluation).

#include <cstddef>
#include <vector>

namespace ovaldem::solver {

// The forces of M pairs: (fx, fy)[k] acts on pair k's
// first body i and its reverse on the second body j; torque[k] turns i and
// torque[M + k] turns j. An element's sum (pair_sums.hpp) reads entry k or
// M + k of its pairs and negates the force of a second body (exact: the
// same bits as a stored reverse). Arrays, not records: the law's loop
// writes them contiguously (a loop that stores records does not vectorise).
struct PairForces {
  std::vector<double> fx, fy;  // [N] per unit thickness, M entries and a 0
  std::vector<double> torque;  // [N m] per unit thickness, 2 M entries and a 0
  void resize(std::size_t pairs);
};

// The geometry of every pair of an evaluation, by pair index, kept where
// asked for (PairForceJob::geometry): the overlap (0: apart), the common normal from the first body to the second and
// the contact point minus each centre.
struct PairGeometry {
  std::vector<double> overlap, nx, ny, ax, ay, bx, by;
  void resize(std::size_t pairs);
};

}  // namespace ovaldem::solver
