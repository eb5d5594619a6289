// SPDX-License-Identifier: MIT
#pragma once
// Rolling resistance at a contact: the elastic-plastic spring-dashpot law
// (Ai, Chen, Rotter and Ooi 2011, their model C; Iwashita and Oda 1998),
// the one LAMMPS' pair_style granular calls `rolling sds`. A contact of
// effective radius R* whose bodies turn at omega_i and omega_j rolls at
//   v_r = R* (omega_j - omega_i)
// (the second body's rolling relative to the first, at the contact). A
// rolling spring carries the rolling displacement xi_r of the contact's
// history, and with a dashpot and a slider it gives a force on the first
// body's rim
//   F_r = k_roll xi_r + gamma_roll v_r,   |F_r| <= mu_r Fn,
// so the torque M = R* F_r turns the first body and -M the second. It is
// the tangential law's shape (contact_law.hpp) on the rolling: the slider
// keeps the spring at what it carries (k_roll xi_r' = F_r while it slides),
// and what the contact dissipates or stores follows the same formulas
// (rolling_losses). In torque and angle units the spring is
// k_r = k_roll R*^2 [N m/rad] and the slider's limit M_r = mu_r R* Fn.
//
// Off by default (mu_r = 0): a contact then has no rolling force, and the
// step never calls this.

#include <algorithm>
#include <cmath>

namespace ovaldem::solver {

// As the user gives them ([material] in a case file: rolling_friction,
// rolling_stiffness, rolling_damping; the plates' contacts take the same).
struct RollingParams {
  double friction = 0.0;   // mu_r, the slider's coefficient (0: no rolling resistance)
  double stiffness = 0.0;  // k_roll [N/m], the spring on the rolling displacement
  double damping = 0.0;    // gamma_roll [N s/m], the dashpot on the rolling velocity
};

struct RollingLaw {
  double mu_r, k_roll, gamma_roll, inv_k_roll;
  bool on() const { return mu_r > 0.0; }
  // Throws std::invalid_argument naming the offending parameter; a slider
  // needs a spring (mu_r > 0 with k_roll = 0 is refused).
  explicit RollingLaw(const RollingParams& p);
};

// One step of a contact's rolling: its force on the first body's rim [N]
// (the torque on it is r_eff times this), given the normal force fn [N],
// the rolling velocity v_r [m/s] and the rolling spring's displacement
// `spring` [m], updated here.
inline double rolling_force(const RollingLaw& law, double fn, double rolling_rate, double dt, double& spring) {
  const double displacement = spring + rolling_rate * dt;
  const double trial = law.k_roll * displacement + law.gamma_roll * rolling_rate;
  const double limit = law.mu_r * std::max(fn, 0.0);
  const bool slides = std::abs(trial) > limit;
  const double force = slides ? std::copysign(limit, trial) : trial;
  spring = slides ? force * law.inv_k_roll : displacement;
  return force;
}

// What the rolling of a contact dissipated in a step [J], as
// contact_losses does for the tangential law: the dashpot's share of the
// force times the rate, and the slider's force times the displacement its
// spring did not keep.
struct RollingLosses {
  double damping = 0.0, sliding = 0.0;
  double total() const { return damping + sliding; }
};
inline RollingLosses rolling_losses(const RollingLaw& law, double rolling_rate, double dt, double force,
                                    double spring_before, double spring_after) {
  return {(force - law.k_roll * spring_after) * rolling_rate * dt,
          force * (spring_before + rolling_rate * dt - spring_after)};
}

// The rolling spring's stored energy [J].
inline double rolling_energy(const RollingLaw& law, double spring) { return 0.5 * law.k_roll * spring * spring; }

// The effective rolling radius of two bodies whose surfaces at the contact
// have radii of curvature rho_i and rho_j [m]: rho_i rho_j / (rho_i + rho_j)
// (two disks: R_i R_j / (R_i + R_j), as LAMMPS' R_eff; a body against a
// plate: its own radius of curvature, the plate's being infinite).
inline double effective_radius(double rho_i, double rho_j) { return rho_i * rho_j / (rho_i + rho_j); }

// The radius of curvature of an ellipse of semi-axes a >= b at the point
// whose outward normal makes the angle phi with its major axis [m], from
// cos phi: rho = a^2 b^2 / (a^2 cos^2 phi + b^2 sin^2 phi)^(3/2): b^2 / a at
// the ends of the major axis, a^2 / b at the ends of the minor axis, a
// disk's radius where a = b. (The step has cos phi from the normal and the
// axis without trigonometry.)
inline double ellipse_curvature_radius_cos(double a, double b, double cos_phi) {
  const double q = a * a * cos_phi * cos_phi + b * b * (1.0 - cos_phi * cos_phi);
  return a * a * b * b / (q * std::sqrt(q));
}
inline double ellipse_curvature_radius(double a, double b, double phi) {
  return ellipse_curvature_radius_cos(a, b, std::cos(phi));
}

}  // namespace ovaldem::solver
