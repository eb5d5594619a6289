#include "solver/specimen.hpp"

#include <cmath>
#include <numbers>
#include <utility>
#include <sstream>
#include <stdexcept>

#include "solver/measures.hpp"

namespace ovaldem {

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
  require(p.deposition_friction_deg >= 0.0 && p.deposition_friction_deg < 90.0,
          "deposition_friction_deg", p.deposition_friction_deg, "must lie in [0, 90) degrees");
  require(p.settled_ke_per_element > 0.0, "settled_ke_per_element", p.settled_ke_per_element, "must be > 0 J");
  require(p.max_time > 0.0, "max_time", p.max_time, "must be > 0 s");
  require(p.settling_damping >= 0.0 && std::isfinite(p.settling_damping), "settling_damping",
          p.settling_damping, "must be a finite rate >= 0 1/s");
  require(p.sigma_v0 > 0.0, "sigma_v0", p.sigma_v0, "must be > 0 Pa");
  require(p.stress_tolerance > 0.0 && p.stress_tolerance < 1.0, "stress_tolerance",
          p.stress_tolerance, "must lie in (0, 1)");
  require(p.servo_gain > 0.0, "servo_gain", p.servo_gain, "must be > 0 m/(s Pa)");
  require(p.servo_max_speed > 0.0, "servo_max_speed", p.servo_max_speed, "must be > 0 m/s");
}

}  // namespace

double specimen_packing_fraction(const World& world) {
  const Particles& p = world.particles();
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    area += std::numbers::pi * p.semi_major[i] * p.semi_minor[i];
  return area / (world.params().width * (world.top().y - world.bottom().y));
}

Specimen prepare_specimen(const WorldParams& base, const PreparationParams& prep,
                          const Progress& progress, int threads) {
  check(prep);
  const long max_steps = std::lround(prep.max_time / base.dt);

  // Free fall and settling with the deposition friction.
  WorldParams deposit = base;
  deposit.contact.friction_deg = prep.deposition_friction_deg;
  World world = make_free_fall(deposit, prep.assembly);
  world.set_threads(threads);
  const double threshold = prep.settled_ke_per_element * static_cast<double>(prep.assembly.count);
  long damped_steps = 0;
  const long fall_steps = settle(
      world, prep.settled_ke_per_element, max_steps,
      [&](double f) {
        if (progress) progress(world, "free fall", f);
      },
      prep.settling_damping, &damped_steps);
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
  plate.drive = PlateDrive::Stress;
  plate.y = top + 1e-4;
  plate.target_stress = prep.sigma_v0;
  plate.servo_gain = prep.servo_gain;
  plate.max_speed = prep.servo_max_speed;

  // Compress until the stress has stayed within tolerance, with the bed at
  // rest, for 10,000 consecutive steps.
  long steps = 0, within = 0;
  while (within < 10000) {
    world.step();
    ++steps;
    const double error = std::abs(plate_stress(world, plate) / prep.sigma_v0 - 1.0);
    within = error < prep.stress_tolerance ? within + 1 : 0;
    if (within == 10000 && kinetic_energy(std::as_const(world).particles()) > threshold) within = 0;
    if (progress && steps % 1000 == 0) progress(world, "compression", static_cast<double>(steps) / max_steps);
    if (steps >= max_steps) {
      std::ostringstream msg;
      msg << "compression did not reach sigma_v0 = " << prep.sigma_v0 << " Pa within "
          << prep.max_time << " s (plate stress " << plate_stress(world, plate)
          << " Pa); check the servo gains or raise preparation.max_time";
      throw std::runtime_error(msg.str());
    }
  }
  const double phi = specimen_packing_fraction(world);
  const double height = world.top().y - world.bottom().y;
  return Specimen{std::move(world), phi, (1.0 - phi) / phi, height, fall_steps, steps, damped_steps};
}

}  // namespace ovaldem
