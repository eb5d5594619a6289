// SPDX-License-Identifier: MIT
#pragma once
// Where a run's energy goes. The specimen (the free elements and every
// contact) takes work from the plates, which move the glued layers and touch
// the free elements, and from gravity; it stores it as elastic energy in the
// contacts and as kinetic energy, and the dashpots and sliders dissipate it:
//
//   W_plates + W_gravity = dE_elastic + dE_kinetic + D_normal + D_tangential + D_sliding + D_rolling
//
// over any stretch of a run; what is left over, over the work in, is the
// balance error (ShearSample::energy_balance_error). Units: J, per the
// out-of-plane thickness t, as the forces.
//
// Discretely: leapfrog has v(n + 1/2) = v(n - 1/2) + F(n) dt / m, so with the
// kinetic energy at step n taken as m v(n - 1/2).v(n + 1/2) / 2 its change
// from n to n + 1 is the trapezoidal work (F(n) + F(n + 1)) / 2 . dx, which
// for a linear spring is exactly the change of its energy k x^2 / 2. What
// the balance then leaves over is the discretisation of the dashpots' work
// and of a contact's turning normal, a fraction of a percent at the paper's
// dt (test Energy.*), or a bug, or a blow-up (ShearParams::max_energy_error).

#include "solver/contact_law.hpp"

namespace ovaldem::solver {

// Accumulated every step since World::reset_ledger() [J].
struct EnergyLedger {
  // Work of the plates' drives on the specimen: minus the contact forces on
  // each plate and its glued layer, dotted with its velocity, times dt.
  double plate_work = 0.0;
  // What the contacts dissipated (contact_losses of every contact, summed):
  // normal and tangential dashpots, sliders, and the rolling resistance's
  // dashpot and slider (rolling_losses; 0 without one).
  ContactLosses dissipated;
};

// What the specimen holds at a step that asked (StepRequest::energy) [J].
struct EnergyState {
  double kinetic = 0.0;    // free elements, m v(n - 1/2).v(n + 1/2) / 2 and I w w / 2
  double elastic = 0.0;    // contact springs: kn delta^2 / 2 + kt xi^2 / 2 (+ k_roll xi_r^2 / 2), pairs and plates
  double rolling = 0.0;    // of `elastic`, what the rolling springs hold (0 without rolling resistance)
  double potential = 0.0;  // of the free elements in gravity, -m g.x (x unwrapped)
};

}  // namespace ovaldem::solver
