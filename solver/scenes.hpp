// SPDX-License-Identifier: MIT
#pragma once
// Scenes written once and shared by the tests, the benchmarks and the app.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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
  // How the cloud is laid out before it falls. kLattice: a square lattice
  // spaced by the largest element's long axis, whatever each element's size
  // and angle (the protocol as first built: for ovals of flatness 0.5 the
  // cloud stands about 3.5 times as tall as the bed it makes). kRows: rows
  // packed by each element's own extent at its angle, the slack of a row
  // shared among its gaps and each row shifted at random, so that the cloud
  // is about as dense as an element's clearance allows and the fall is
  // short (issue 52).
  enum class Cloud { kLattice, kRows };
  Cloud cloud = Cloud::kLattice;
};

// Elements placed without overlap above a fixed bottom plate at y = 0, on a
// jittered lattice or in packed rows (AssemblySpec::cloud), with random
// orientations and small random horizontal velocities, ready to fall freely
// under gravity into the periodic cell.
World make_free_fall(const WorldParams& params, const AssemblySpec& spec);

// One stage of a preparation (issue 52: where its steps go): how many steps
// it took, the simulated and the wall-clock time, what ended it, and what
// its steps cost: the neighbour-list rebuilds they made and the share of
// its element-steps in which the element touched nothing (free flight: the
// most that a step skipping such elements could save). A record read from
// a run prepared before ovaldem counted these holds -1 for both.
struct PreparationStage {
  std::string name;  // "fall", "landing", "settling" or "compression"
  long steps = 0;
  double time = 0.0;     // simulated [s]
  double wall = 0.0;     // wall-clock [s]
  std::string ended_by;  // the criterion that ended it
  long rebuilds = 0;
  double free_flight = 0.0;  // in [0, 1], sampled at the 1000-step checks
};

// Measures a preparation's stages, one after another, on `world`: `sample`
// counts the elements in free flight now for the `steps` taken since the
// last sample; `close` makes a stage's record from its steps and what ended
// it, with the wall time and the rebuilds since the last close (or since
// the meter was made), and starts the next stage's.
class StageMeter {
 public:
  explicit StageMeter(const World& world);
  void sample(long steps);
  PreparationStage close(std::string name, long steps, std::string ended_by);

 private:
  const World& world_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  long rebuilds_at_start_;
  double free_element_steps_ = 0.0;
};

// What `settle` did: its steps and its three stages. The fall ends once the settling energy has fallen below half its
// peak (the cloud has met the bed), the landing once it is below 100 times
// the criterion (the bed has landed: damping may start), the settling at
// the criterion; each is judged at the 1000-step checks.
struct Settling {
  long steps = 0;
  std::vector<PreparationStage> stages;
};

// Steps `world` until its settling energy (measures.hpp) per element falls
// below ke_per_element [J] (checked every 1000 steps, after at least
// 20,000) or max_steps pass. Once the bed has landed (settling energy below
// 100 times the criterion), `damping` [1/s] damps the velocities until it
// returns (World::set_damping; it leaves the world undamped).
// `progress` gets the fraction of max_steps done.
Settling settle(World& world, double ke_per_element, long max_steps, const std::function<void(double)>& progress = {},
                double damping = 0.0);

}  // namespace ovaldem::solver
