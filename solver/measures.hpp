// SPDX-License-Identifier: MIT
#pragma once
// Scalar measures of a state: energies, packing, coordination, a state hash.

#include <cstdint>

#include "solver/particles.hpp"

namespace ovaldem::solver {

class World;

// Translational plus rotational kinetic energy [J] of the whole thickness t,
// from the leapfrog half-step velocities.
double kinetic_energy(const Particles& p);

// The kinetic energy [J] of the motions that can change a packing:
// translation, and the rotation of ovals. A disk spinning about its centre
// moves nothing; without friction (a frictionless deposition) nothing acts
// on its spin either, and it would keep a settled bed "moving" forever.
double settling_energy(const Particles& p);

// Mean number of particle-particle contacts per element, 2 C / N.
double coordination_number(const World& world);

// Elements touching nothing, neither another element nor a plate, at the
// last force evaluation: in free flight, as most of a falling cloud is.
int free_element_count(const World& world);

// FNV-1a hash of the bits of positions, angles and velocities, by element id.
std::uint64_t state_hash(const Particles& p);

}  // namespace ovaldem::solver
