#pragma once
// Scalar measures of a state: energies, packing, coordination, a state hash.

#include <cstdint>

#include "solver/particles.hpp"

namespace ovaldem {

class World;

// Translational plus rotational kinetic energy [J] of the whole thickness t,
// from the leapfrog half-step velocities.
double kinetic_energy(const Particles& p);

// Fraction of the strip y_lo <= y < y_hi of the periodic cell [0, width)
// covered by elements, sampled on a regular nx * ny grid against the exact
// element shapes (resolution error ~ 1/nx).
double packing_fraction(const Particles& p, double width, double y_lo, double y_hi,
                        int nx = 800, int ny = 800);

// Height of the bed surface: the mean top (y + support half-height) of the
// highest element in each of `columns` vertical slices of the cell.
double surface_height(const Particles& p, double width, int columns);

// Mean number of particle-particle contacts per element, 2 C / N.
double coordination_number(const World& world);

// FNV-1a hash of the bits of positions, angles and velocities.
std::uint64_t state_hash(const Particles& p);

}  // namespace ovaldem
