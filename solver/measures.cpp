// SPDX-License-Identifier: MIT
#include "solver/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem::solver {

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + p.inertia[i] * p.omega[i] * p.omega[i]);
  return e;
}

double settling_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double spin = p.semi_major[i] != p.semi_minor[i] ? p.inertia[i] * p.omega[i] * p.omega[i] : 0.0;
    e += 0.5 * (p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + spin);
  }
  return e;
}

double coordination_number(const World& world) {
  return 2.0 * world.contact_count() / static_cast<double>(world.particles().size());
}

int free_element_count(const World& world) {
  const std::size_t n = world.particles().size();
  std::vector<std::uint8_t> touches(n, 0);
  const ContactPairs& pairs = world.neighbors().pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.touching[k])
      touches[static_cast<std::size_t>(pairs.i[k])] = touches[static_cast<std::size_t>(pairs.j[k])] = 1;
  for (const Plate* plate : {&world.bottom(), &world.top()})
    if (plate->touching.size() == n)
      for (std::size_t s = 0; s < n; ++s) touches[s] |= plate->touching[s];
  return static_cast<int>(std::count(touches.begin(), touches.end(), std::uint8_t{0}));
}

std::uint64_t state_hash(const Particles& p) {
  // In the order of the stable ids, so that the hash is of the state, not
  // of where its elements happen to be stored.
  std::vector<std::size_t> slot(p.size());
  for (std::size_t s = 0; s < p.size(); ++s) slot[static_cast<std::size_t>(p.id[s])] = s;
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h, &slot](const std::vector<double>& v) {
    for (std::size_t s : slot) {
      std::uint64_t bits;
      std::memcpy(&bits, &v[s], sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega}) mix(*v);
  return h;
}

}  // namespace ovaldem::solver
