#pragma once
// Small worlds shared by the tests.

#include "solver/world.hpp"

namespace ovaldem::test {

// Paper Table 1 parameters, no gravity, 8 cm periodic cell.
inline WorldParams no_gravity(double dt = 2e-6) {
  WorldParams w;
  w.gravity_y = 0.0;
  w.dt = dt;
  return w;
}

// The tests' small specimens: a 3 cm periodic cell, Table 1, gravity on.
inline WorldParams small_cell() {
  WorldParams w;
  w.width = 0.03;
  return w;
}

// Mass of a disk of diameter d per unit thickness (rho = 2650 kg/m^3).
inline double disk_mass(double d) { return 2650.0 * 3.14159265358979323846 * d * d / 4.0; }

}  // namespace ovaldem::test
