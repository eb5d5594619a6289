// SPDX-License-Identifier: MIT
#include "solver/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ovaldem::solver {

double critical_time_step(const Particles& p, const ContactParams& contact, const ContactParams& wall) {
  const double k = std::max({contact.kn, contact.kt, wall.kn, wall.kt});
  double omega2_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0 && p.inv_inertia[i] == 0.0) continue;  // fully locked
    const double a = p.semi_major[i];
    const double omega2 = k * (p.inv_mass[i] + a * a * p.inv_inertia[i]);
    omega2_max = std::max(omega2_max, omega2);
  }
  if (omega2_max == 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(omega2_max);
}

}  // namespace ovaldem::solver
