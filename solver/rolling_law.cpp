// SPDX-License-Identifier: MIT
#include "solver/rolling_law.hpp"

#include <sstream>
#include <stdexcept>

namespace ovaldem::solver {

RollingLaw::RollingLaw(const RollingParams& p)
    : mu_r(p.friction),
      k_roll(p.stiffness),
      gamma_roll(p.damping),
      inv_k_roll(p.stiffness > 0.0 ? 1.0 / p.stiffness : 0.0) {
  auto require = [](bool ok, const char* key, double value, const char* rule) {
    if (ok) return;
    std::ostringstream msg;
    msg << "rolling parameter " << key << " = " << value << " is invalid: " << rule;
    throw std::invalid_argument(msg.str());
  };
  require(std::isfinite(p.friction) && p.friction >= 0.0, "rolling_friction", p.friction,
          "the rolling friction coefficient must be >= 0");
  require(std::isfinite(p.stiffness) && p.stiffness >= 0.0, "rolling_stiffness", p.stiffness,
          "the rolling stiffness must be >= 0 N/m");
  require(std::isfinite(p.damping) && p.damping >= 0.0, "rolling_damping", p.damping,
          "the rolling damping must be >= 0 N s/m");
  require(p.friction == 0.0 || p.stiffness > 0.0, "rolling_stiffness", p.stiffness,
          "a rolling friction needs a rolling spring (> 0 N/m) to hold the torque below its limit");
}

}  // namespace ovaldem::solver
