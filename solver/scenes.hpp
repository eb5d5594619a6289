// SPDX-License-Identifier: MIT
#pragma once
// Scenes written once and shared by the tests, the benchmarks and the app.

#include <cstdint>
#include <functional>

#include "solver/world.hpp"

namespace ovaldem::solver {

// The paper's assembly (section 2): `count` elements with equivalent
// diameters uniform in [d_min, d_max] (mean 3 mm), all of one flatness ratio
// (short/long axis; 1 = disks, 0.5 = the paper's ovals). An oval of
// equivalent diameter d has the disk's area: long diameter d/sqrt(flatness),
// short diameter d*sqrt(flatness).
struct AssemblySpec {
  int count = 1000;
  double d_min = 2.4e-3;  // [m]
  double d_max = 3.6e-3;  // [m]
  double flatness = 1.0;
  std::uint64_t seed = 1;
};

// Elements placed without overlap on a jittered lattice above a fixed bottom
// plate at y = 0 (random orientations, small random horizontal velocities),
// ready to fall freely under gravity into the periodic cell.
World make_free_fall(const WorldParams& params, const AssemblySpec& spec);

// Steps `world` until its settling energy (measures.hpp) per element falls
// below ke_per_element [J] (checked every 1000 steps, after at least
// 20,000) or max_steps pass. Once the bed has landed (settling energy below
// 100 times the criterion), `damping` [1/s] damps the velocities until it
// returns (World::set_damping; it leaves the world undamped). Returns the
// steps taken and, in *damped_steps, how many of them were damped.
// `progress` gets the fraction of max_steps done.
long settle(World& world, double ke_per_element, long max_steps, const std::function<void(double)>& progress = {},
            double damping = 0.0, long* damped_steps = nullptr);

}  // namespace ovaldem::solver
