// SPDX-License-Identifier: MIT
#include "solver/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ovaldem::solver {

double critical_time_step(const Particles& p, const ContactParams& contact, const ContactParams& wall) {
  const double k = std::max({contact.kn, contact.kt, wall.kn, wall.kt});
  // A rolling spring k_roll on the rolling displacement R* theta is a
  // torsion spring k_roll R*^2 (rolling_law.hpp), with R* at most the
  // largest radius of curvature a^2 / b (against a plate).
  const double k_roll = std::max(contact.rolling.stiffness, wall.rolling.stiffness);
  double omega2_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0.0 && p.inv_inertia[i] == 0.0) continue;  // fully locked
    const double a = p.semi_major[i];
    const double rho = a * a / p.semi_minor[i];
    const double omega2 = k * (p.inv_mass[i] + a * a * p.inv_inertia[i]) + k_roll * rho * rho * p.inv_inertia[i];
    omega2_max = std::max(omega2_max, omega2);
  }
  if (omega2_max == 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 / std::sqrt(omega2_max);
}

}  // namespace ovaldem::solver
