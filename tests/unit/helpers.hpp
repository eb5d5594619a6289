// SPDX-License-Identifier: MIT
#pragma once
// Small worlds shared by the tests.

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "solver/specimen.hpp"
#include "solver/world.hpp"

namespace ovaldem::test {

// Paper Table 1 parameters, no gravity, 8 cm periodic cell.
inline solver::WorldParams no_gravity(double dt = 2e-6) {
  solver::WorldParams w;
  w.gravity_y = 0.0;
  w.dt = dt;
  return w;
}

// The tests' small specimens: a 3 cm periodic cell, Table 1, gravity on.
inline solver::WorldParams small_cell() {
  solver::WorldParams w;
  w.width = 0.03;
  return w;
}

// Two disks of radii 1.5 and 1.2 mm on the line y = 5 cm, at x_a and x_b,
// moving along it at v_a and v_b.
inline solver::World two_disks(const solver::WorldParams& w, double xa, double xb, double va, double vb) {
  solver::Particles p;
  p.add(xa, 0.05, 0.0, 1.5e-3, 1.5e-3, w.density, w.thickness);
  p.add(xb, 0.05, 0.0, 1.2e-3, 1.2e-3, w.density, w.thickness);
  p.vx[0] = va;
  p.vx[1] = vb;
  return solver::World(w, std::move(p));
}

// A specimen of `prep` in `world` (default the 3 cm cell), prepared once per
// test process for each set of parameters and shared by every test that
// asks for it: preparing one takes seconds, and the suites only copy it.
inline const solver::Specimen& cached_specimen(const solver::PreparationParams& prep,
                                               const solver::WorldParams& world = small_cell()) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<solver::Specimen>> cache;
  std::ostringstream key;
  key.precision(17);
  const solver::AssemblySpec& a = prep.assembly;
  key << a.count << ' ' << a.flatness << ' ' << a.d_min << ' ' << a.d_max << ' ' << a.seed << ' '
      << prep.deposition_friction_deg << ' ' << prep.settling_damping << ' ' << prep.settled_ke_per_element << ' '
      << prep.max_time << ' ' << prep.sigma_v0 << ' ' << static_cast<int>(prep.density.kind) << ' '
      << prep.density.value << ' ' << world.width << ' ' << world.gravity_y << ' ' << world.dt << ' '
      << world.contact.kn << ' ' << world.contact.friction_deg;
  std::lock_guard lock(mutex);
  std::unique_ptr<solver::Specimen>& s = cache[key.str()];
  if (!s) s = std::make_unique<solver::Specimen>(solver::prepare_specimen(world, prep));
  return *s;
}

// A small dense specimen (the paper's 5 deg deposition friction,
// 0.06 kgf/cm2) of `count` elements in the 3 cm cell.
inline const solver::Specimen& small_dense_specimen(int count, double flatness) {
  solver::PreparationParams prep;
  prep.assembly.count = count;
  prep.assembly.flatness = flatness;
  prep.deposition_friction_deg = 5.0;
  return cached_specimen(prep);
}

// The median of `values` (not empty); +inf counts as a value.
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Mass of a disk of diameter d per unit thickness (rho = 2650 kg/m^3).
inline double disk_mass(double d) { return 2650.0 * 3.14159265358979323846 * d * d / 4.0; }

}  // namespace ovaldem::test
