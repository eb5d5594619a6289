// SPDX-License-Identifier: MIT
#pragma once
// From a contact's geometry and the bodies' velocities to what the contact
// law takes (approach and slip rates), and from the law's magnitudes back to
// a force vector: shared by particle pairs and plate contacts.

#include "solver/collide.hpp"
#include "solver/contact_law.hpp"

namespace ovaldem::solver {

// Relative velocity of body 2 with respect to body 1 at the contact point,
// resolved along the normal (as an approach rate) and the tangent t = perp(n).
struct ContactKinematics {
  double approach_rate, slip_rate;
};

inline ContactKinematics kinematics(const ContactGeometry& g, double v1x, double v1y, double w1, double v2x, double v2y,
                                    double w2) {
  // v + omega x r, with omega x r = omega * (-r_y, r_x) in 2D.
  const double rx = (v2x - w2 * g.by) - (v1x - w1 * g.ay);
  const double ry = (v2y + w2 * g.bx) - (v1y + w1 * g.ax);
  return {-(rx * g.nx + ry * g.ny), -rx * g.ny + ry * g.nx};
}

// Force on body 1 from the law's magnitudes: -Fn n + Ft t.
struct Force2 {
  double x, y;
};
inline Force2 force_on_first(const ContactGeometry& g, const ContactForce& f) {
  return {-f.normal * g.nx - f.tangential * g.ny, -f.normal * g.ny + f.tangential * g.nx};
}

}  // namespace ovaldem::solver
