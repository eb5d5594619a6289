// SPDX-License-Identifier: MIT
#pragma once
// Critical time step of the explicit central-difference scheme.

#include "solver/contact_law.hpp"
#include "solver/particles.hpp"

namespace ovaldem::solver {

// dt_crit = 2 / omega_max over all particles, where omega_max is the highest
// frequency of one particle held by one contact spring k = max(kn, kt) of
// either law: a spring acting at arm a (the semi-major axis) on a body of mass
// m and inertia I gives omega^2 = (k/m) (1 + m a^2 / I) (3k/m for a disk),
// and a rolling spring adds k_roll R*^2 / I with R* <= a^2 / b.
// Several contacts raise the frequency further; users keep dt well below.
double critical_time_step(const Particles& p, const ContactParams& contact, const ContactParams& wall);

}  // namespace ovaldem::solver
