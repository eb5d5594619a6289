#include "solver/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem {

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                p.inertia[i] * p.omega[i] * p.omega[i]);
  return e;
}

double coordination_number(const World& world) {
  return 2.0 * world.contact_count() / static_cast<double>(world.particles().size());
}

std::uint64_t state_hash(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::vector<double>& v) {
    for (double d : v) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega}) mix(*v);
  return h;
}

}  // namespace ovaldem
