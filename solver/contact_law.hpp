// SPDX-License-Identifier: MIT
#pragma once
// The paper's contact law (section 2, Fig. 3): a Voigt model (spring + dashpot)
// in the normal and in the tangential direction, and a Coulomb slider
// |Ft| <= c + Fn tan(phi_mu). The law never sees shapes: it takes the
// overlap, its rate and the tangential velocity from the contact geometry
// and returns the force magnitudes; contact_losses says what they dissipated.
// A contact may also resist rolling (rolling_law.hpp; off in the paper).

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/rolling_law.hpp"

namespace ovaldem::solver {

// Parameters as the user gives them; Table 1 of the paper by default.
struct ContactParams {
  double kn = 6.6e7;           // normal spring [N/m]
  double kt = 6.6e7;           // tangential spring [N/m]
  double eta_n = 200.0;        // normal dashpot [N s/m]
  double eta_t = 0.8;          // tangential dashpot [N s/m]
  double friction_deg = 27.0;  // inter-particle friction angle phi_mu [deg]
  double cohesion = 0.0;       // c [N]; zero in the paper
  // The Voigt element can pull while the overlap closes fast; a granular
  // contact cannot. true: Fn = max(0, kn*delta + eta_n*ddelta/dt).
  bool no_tension = true;
  RollingParams rolling;  // rolling resistance (rolling_law.hpp); none in the paper
};

// Validated, precomputed form used in the inner loop.
struct ContactLaw {
  double kn, kt, eta_n, eta_t, mu, cohesion, inv_kt;
  bool no_tension;
  RollingLaw rolling;

  // Throws std::invalid_argument naming the offending parameter.
  explicit ContactLaw(const ContactParams& p);
};

struct ContactForce {
  double normal;      // Fn >= 0 (no_tension), pushes the pair apart [N]
  double tangential;  // Ft along the contact tangent t, acting on the first body [N]
};

// overlap: delta > 0 [m]; approach_rate: d(delta)/dt [m/s];
// slip_rate: tangential velocity of the second body relative to the first at
// the contact point, along t [m/s]; spring: the incremental tangential spring
// elongation carried by the contact [m], updated here.
//
// The tangential spring is stored as a scalar along the current tangent: in
// 2D that is the incremental spring rotated into the new tangent each step
// with its length kept.
inline ContactForce contact_force(const ContactLaw& law, double overlap, double approach_rate, double slip_rate,
                                  double dt, double& spring) {
  // Written without branches, so that a loop over many contacts vectorises.
  double fn = law.kn * overlap + law.eta_n * approach_rate;
  fn = law.no_tension ? std::max(fn, 0.0) : fn;
  const double elongation = spring + slip_rate * dt;
  const double trial = law.kt * elongation + law.eta_t * slip_rate;
  const double limit = law.cohesion + law.mu * std::max(fn, 0.0);
  // Slider active: the force sits on the Coulomb limit and the spring is
  // reset to carry exactly that force (Cundall & Strack 1979).
  const bool slides = std::abs(trial) > limit;
  const double ft = slides ? std::copysign(limit, trial) : trial;
  spring = slides ? ft * law.inv_kt : elongation;
  return {fn, ft};
}

// What a contact dissipated in a step [J] (per thickness t, as the forces),
// for the energy balance (energy.hpp), from the force the law gave, the
// rates it took and the tangential spring before and after it: the
// dashpots' share of each force (the force less its spring's) times the
// rate, and the slider's force times the slip its spring did not keep.
//  - normal: (Fn - kn delta) d(delta)/dt dt; with the no-tension clamp that
//    is -kn delta d(delta)/dt dt > 0 while Fn is held at 0;
//  - tangential: (Ft - kt xi') v_t dt = eta_t v_t^2 dt while the contact
//    sticks, 0 while it slides (then xi' = Ft / kt);
//  - sliding: Ft (xi + v_t dt - xi'), 0 while it sticks.
// A contact given no force and no spring (one that is not touching)
// dissipates nothing, so that a loop can mask the force alone.
// `rolling` is what the rolling resistance dissipated (rolling_losses: its
// dashpot and its slider), 0 where a contact has none.
struct ContactLosses {
  double normal = 0.0, tangential = 0.0, sliding = 0.0, rolling = 0.0;
  double total() const { return normal + tangential + sliding + rolling; }
  ContactLosses& operator+=(const ContactLosses& o) {
    normal += o.normal;
    tangential += o.tangential;
    sliding += o.sliding;
    rolling += o.rolling;
    return *this;
  }
};
inline ContactLosses contact_losses(const ContactLaw& law, double overlap, double approach_rate, double slip_rate,
                                    double dt, const ContactForce& f, double spring_before, double spring_after) {
  return {(f.normal - law.kn * overlap) * approach_rate * dt, (f.tangential - law.kt * spring_after) * slip_rate * dt,
          f.tangential * (spring_before + slip_rate * dt - spring_after)};
}

}  // namespace ovaldem::solver
