// SPDX-License-Identifier: MIT
#include "solver/specimen.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/measures.hpp"

namespace ovaldem::solver {

namespace {

double plate_stress(const World& w, const Plate& plate) {
  return std::abs(plate.boundary_fy()) / (w.params().width * w.params().thickness);
}

void check(const PreparationParams& p) {
  auto require = [](bool ok, const char* key, double v, const char* rule) {
    if (ok) return;
    std::ostringstream msg;
    msg << "preparation parameter " << key << " = " << v << " is invalid: " << rule;
    throw std::invalid_argument(msg.str());
  };
  require(p.deposition_friction_deg >= 0.0 && p.deposition_friction_deg < 90.0, "deposition_friction_deg",
          p.deposition_friction_deg, "must lie in [0, 90) degrees");
  require(p.settled_ke_per_element > 0.0, "settled_ke_per_element", p.settled_ke_per_element, "must be > 0 J");
  require(p.max_time > 0.0, "max_time", p.max_time, "must be > 0 s");
  require(p.settling_damping >= 0.0 && std::isfinite(p.settling_damping), "settling_damping", p.settling_damping,
          "must be a finite rate >= 0 1/s");
  require(p.sigma_v0 > 0.0, "sigma_v0", p.sigma_v0, "must be > 0 Pa");
  require(p.stress_tolerance > 0.0 && p.stress_tolerance < 1.0, "stress_tolerance", p.stress_tolerance,
          "must lie in (0, 1)");
  require(p.servo_gain > 0.0, "servo_gain", p.servo_gain, "must be > 0 m/(s Pa)");
  require(p.servo_max_speed > 0.0, "servo_max_speed", p.servo_max_speed, "must be > 0 m/s");
  if (p.density.kind == DensityTarget::Kind::kNone) return;
  require(p.density.kind == DensityTarget::Kind::kVoidRatio || (p.density.value >= 0.0 && p.density.value <= 1.0),
          "target_relative_density", p.density.value, "must lie in [0, 1]");
  require(p.density.value > 0.0 || p.density.kind == DensityTarget::Kind::kRelativeDensity, "target_void_ratio",
          p.density.value, "must be > 0");
  require(p.density.tolerance > 0.0, "density_tolerance", p.density.tolerance, "must be > 0");
  require(p.density.loosest_friction_deg > 0.0 && p.density.loosest_friction_deg < 90.0, "loosest_friction_deg",
          p.density.loosest_friction_deg, "must lie in (0, 90) degrees");
  require(p.density.max_trials >= 1, "density_trials", p.density.max_trials, "must be >= 1");
}

}  // namespace

double specimen_packing_fraction(const World& world) {
  const Particles& p = world.particles();
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) area += std::numbers::pi * p.semi_major[i] * p.semi_minor[i];
  return area / (world.params().width * (world.top().y - world.bottom().y));
}

namespace {

// One deposition at prep.deposition_friction_deg, settled and compressed.
Specimen prepare_one(const WorldParams& base, const PreparationParams& prep, const Progress& progress, int threads) {
  const long max_steps = std::lround(prep.max_time / base.dt);

  // Free fall and settling with the deposition friction.
  WorldParams deposit = base;
  deposit.contact.friction_deg = prep.deposition_friction_deg;
  World world = make_free_fall(deposit, prep.assembly);
  world.set_threads(threads);
  const double threshold = prep.settled_ke_per_element * static_cast<double>(prep.assembly.count);
  Settling settling = settle(
      world, prep.settled_ke_per_element, max_steps,
      [&](double f) {
        if (progress) progress(world, "free fall", f);
      },
      prep.settling_damping);
  const double moving = settling_energy(std::as_const(world).particles());
  if (moving >= threshold) {
    std::ostringstream msg;
    msg << "free fall did not settle within " << prep.max_time << " s (kinetic energy " << moving
        << " J); raise preparation.max_time";
    throw std::runtime_error(msg.str());
  }

  // The material's friction from now on, and a top plate just above the
  // highest element.
  world.set_contact(base.contact);
  double top = 0.0;
  const Particles& p = world.particles();
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.y[i] + std::sqrt(p.m22[i]));
  Plate& plate = world.top();
  plate.active = true;
  plate.drive = PlateDrive::kStress;
  plate.y = top + 1e-4;
  plate.target_stress = prep.sigma_v0;
  plate.servo_gain = prep.servo_gain;
  plate.max_speed = prep.servo_max_speed;

  // Compress until the stress has stayed within tolerance, with the bed at
  // rest, for 10,000 consecutive steps.
  StageMeter meter(world);
  long steps = 0, within = 0;
  while (within < 10000) {
    world.step();
    ++steps;
    const double error = std::abs(plate_stress(world, plate) / prep.sigma_v0 - 1.0);
    within = error < prep.stress_tolerance ? within + 1 : 0;
    if (within == 10000 && kinetic_energy(std::as_const(world).particles()) > threshold) within = 0;
    if (steps % 1000 == 0) {
      meter.sample(1000);
      if (progress) progress(world, "compression", static_cast<double>(steps) / max_steps);
    }
    if (steps >= max_steps) {
      std::ostringstream msg;
      msg << "compression did not reach sigma_v0 = " << prep.sigma_v0 << " Pa within " << prep.max_time
          << " s (plate stress " << plate_stress(world, plate)
          << " Pa); check the servo gains or raise preparation.max_time";
      throw std::runtime_error(msg.str());
    }
  }
  meter.sample(steps % 1000);
  std::vector<PreparationStage> stages = std::move(settling.stages);
  stages.push_back(meter.close("compression", steps,
                               "sigma_v within compression.tolerance of sigma_v0, the bed at rest, for 10,000 steps"));
  const double phi = specimen_packing_fraction(world);
  const double height = world.top().y - world.bottom().y;
  return Specimen{std::move(world), phi, (1.0 - phi) / phi, height, std::move(stages)};
}

// The density search (DensityTarget). The void ratio falls with the
// deposition friction's fall, not strictly (a packing is chaotic to a few
// thousandths): bisection keeps the bracket whose ends straddle the target.
Specimen prepare_at_density(const WorldParams& base, const PreparationParams& prep, const Progress& progress,
                            int threads) {
  const DensityTarget& d = prep.density;
  DensitySearch search;
  auto trial = [&](double friction) {
    PreparationParams p = prep;
    p.deposition_friction_deg = friction;
    Specimen s = prepare_one(base, p, progress, threads);
    search.trials.push_back({friction, s.void_ratio});
    return s;
  };
  Specimen dense = trial(0.0);
  Specimen loose = trial(d.loosest_friction_deg);
  search.e_min = dense.void_ratio;
  search.e_max = loose.void_ratio;
  const bool by_void_ratio = d.kind == DensityTarget::Kind::kVoidRatio;
  search.e_target = by_void_ratio ? d.value : search.e_max - d.value * (search.e_max - search.e_min);
  if (search.e_target < search.e_min - d.tolerance || search.e_target > search.e_max + d.tolerance) {
    std::ostringstream msg;
    msg << "preparation." << (by_void_ratio ? "target_void_ratio" : "target_relative_density") << " = " << d.value
        << " (void ratio " << search.e_target << ") is out of reach: the preparation makes void ratios from "
        << search.e_min << " (frictionless deposition) to " << search.e_max << " (deposition at "
        << d.loosest_friction_deg << " deg) for this assembly";
    throw std::invalid_argument(msg.str());
  }
  auto done = [&](Specimen s) {
    s.density_search = search;
    return s;
  };
  if (std::abs(dense.void_ratio - search.e_target) <= d.tolerance) return done(std::move(dense));
  if (std::abs(loose.void_ratio - search.e_target) <= d.tolerance) return done(std::move(loose));
  double lo = 0.0, hi = d.loosest_friction_deg;  // e(lo) < target < e(hi)
  for (int k = 0; k < d.max_trials; ++k) {
    const double mid = 0.5 * (lo + hi);
    Specimen s = trial(mid);
    if (std::abs(s.void_ratio - search.e_target) <= d.tolerance) return done(std::move(s));
    (s.void_ratio < search.e_target ? lo : hi) = mid;
  }
  std::ostringstream msg;
  msg << "no specimen within " << d.tolerance << " of void ratio " << search.e_target << " after "
      << search.trials.size() << " preparations (deposition friction bracketed in [" << lo << ", " << hi
      << "] deg); raise preparation.density_trials or density_tolerance";
  throw std::runtime_error(msg.str());
}

}  // namespace

Specimen prepare_specimen(const WorldParams& base, const PreparationParams& prep, const Progress& progress,
                          int threads) {
  check(prep);
  if (prep.density.kind == DensityTarget::Kind::kNone) return prepare_one(base, prep, progress, threads);
  return prepare_at_density(base, prep, progress, threads);
}

}  // namespace ovaldem::solver
