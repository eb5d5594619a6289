// SPDX-License-Identifier: MIT
#include "solver/contact_law.hpp"

#include <numbers>
#include <sstream>
#include <stdexcept>

namespace ovaldem::solver {

namespace {
void require(bool ok, const char* key, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "contact parameter " << key << " = " << value << " is invalid: " << rule;
  throw std::invalid_argument(msg.str());
}
}  // namespace

ContactLaw::ContactLaw(const ContactParams& p)
    : kn(p.kn),
      kt(p.kt),
      eta_n(p.eta_n),
      eta_t(p.eta_t),
      mu(std::tan(p.friction_deg * std::numbers::pi / 180.0)),
      cohesion(p.cohesion),
      inv_kt(p.kt > 0.0 ? 1.0 / p.kt : 0.0),
      no_tension(p.no_tension),
      rolling(p.rolling) {
  require(std::isfinite(p.kn) && p.kn > 0.0, "kn", p.kn, "the normal stiffness must be > 0 N/m");
  require(std::isfinite(p.kt) && p.kt >= 0.0, "kt", p.kt, "the tangential stiffness must be >= 0 N/m");
  require(std::isfinite(p.eta_n) && p.eta_n >= 0.0, "eta_n", p.eta_n, "the normal viscosity must be >= 0 N s/m");
  require(std::isfinite(p.eta_t) && p.eta_t >= 0.0, "eta_t", p.eta_t, "the tangential viscosity must be >= 0 N s/m");
  require(std::isfinite(p.friction_deg) && p.friction_deg >= 0.0 && p.friction_deg < 90.0, "friction_deg",
          p.friction_deg, "the friction angle must lie in [0, 90) degrees");
  require(std::isfinite(p.cohesion) && p.cohesion >= 0.0, "cohesion", p.cohesion, "the cohesion must be >= 0 N");
}

}  // namespace ovaldem::solver
