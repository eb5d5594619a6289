// SPDX-License-Identifier: MIT
#pragma once
// Specimen preparation (paper section 3): elements generated without overlap
// above the bottom plate, free fall under 1 g into the periodic cell,
// settling, then one-dimensional compression by a servo-controlled top plate
// to the initial vertical stress sigma_v0.
//
// Dense or loose is a deposition knob: the inter-particle friction angle
// during the fall and the settling (frictionless grains pack densely, rough
// ones loosely: the standard way to set the density of DEM specimens). It is
// set back to the material's value before compression.

#include <functional>
#include <optional>
#include <vector>

#include "solver/scenes.hpp"

namespace ovaldem::solver {

// A specimen at a chosen density: the deposition friction is searched for,
// by bisection between the two ends of what the preparation can make
// (frictionless deposition, the densest, gives e_min; deposition at
// loosest_friction_deg gives e_max), each trial settled and compressed to
// sigma_v0 like any specimen, until the void ratio lies within tolerance of
// the target. Relative density D_r = (e_max - e) / (e_max - e_min) of the
// same assembly (elements, seed, cell), so it means the same for every shape.
struct DensityTarget {
  enum class Kind { kNone, kVoidRatio, kRelativeDensity };
  Kind kind = Kind::kNone;
  double value = 0.0;                  // the void ratio, or D_r in [0, 1]
  double tolerance = 0.005;            // on the void ratio
  double loosest_friction_deg = 45.0;  // the deposition friction of e_max [deg]
  int max_trials = 10;                 // bisection trials after the two ends
};

// What the search did: the ends, the target and every trial in order.
struct DensitySearch {
  double e_min = 0.0, e_max = 0.0, e_target = 0.0;
  struct Trial {
    double friction_deg, void_ratio;
  };
  std::vector<Trial> trials;  // the two ends first
};

struct PreparationParams {
  AssemblySpec assembly;
  double deposition_friction_deg = 27.0;  // the dense/loose knob [deg]
  double settled_ke_per_element = 1e-8;   // settling criterion: settling_energy per element [J]
  // Viscous damping [1/s] once the fallen bed has landed (scenes.hpp:
  // settle), off again before compression; 0: none. A numerical aid for
  // depositions that would oscillate for seconds (frictionless grains).
  double settling_damping = 0.0;
  double max_time = 2.0;  // per stage, simulated [s]

  double sigma_v0 = 0.06 * 98066.5;  // target vertical stress [Pa]
  double stress_tolerance = 0.01;    // relative, held at the end
  double servo_gain = 3e-7;          // [m/(s Pa)]
  double servo_max_speed = 0.05;     // [m/s]
  DensityTarget density;             // kind None: deposition_friction_deg as given
};

// Progress callbacks receive the world (to watch it), a stage name and a
// fraction in [0, 1], every 1000 steps; the run waits while one runs.
using Progress = std::function<void(const World& world, const char* stage, double fraction)>;

struct Specimen {
  World world;
  double packing_fraction;  // element area / cell area between the plates
  double void_ratio;        // (1 - packing) / packing
  double height;            // between the plates [m]
  // Where its preparation's steps went: fall, landing, settling (scenes.hpp:
  // settle) and compression; with a density target, those of the trial kept.
  std::vector<PreparationStage> stages;
  std::optional<DensitySearch> density_search = std::nullopt;  // with a density target
};

// Validates, then runs free fall, settling and compression (with a density
// target: the search above, every trial so). Throws std::invalid_argument
// for bad parameters or a target outside [e_min, e_max] (naming the range),
// and std::runtime_error when a stage does not converge within max_time or
// no trial lands within the tolerance.
// `threads` step the solver (the result does not depend on them).
Specimen prepare_specimen(const WorldParams& world, const PreparationParams& prep, const Progress& progress = {},
                          int threads = 1);

// Area of the elements over the area between the plates.
double specimen_packing_fraction(const World& world);

}  // namespace ovaldem::solver
