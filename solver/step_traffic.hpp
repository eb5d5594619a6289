// SPDX-License-Identifier: MIT
#pragma once
// The bytes a time step moves between the cores and memory, phase by phase,
// per element: what the loops of each phase stream of the arrays they read
// and write. A model of the code beside it, for the benchmarks (these
// machines expose no hardware counters to check it against):
//   - an array a phase reads counts its bytes once, one it writes once
//     more, and one it writes without reading it first counts twice (the
//     line is fetched before it is written: write-allocate);
//   - what pairs gather of their elements (positions, velocities, shapes)
//     counts once per element: neighbours are near in memory
//     (spatial_order.hpp), so a gathered element is mostly in cache;
//   - the rebuild counts what it streams per rebuild, spread over the steps
//     between two rebuilds; one rebuild in kReorderEvery also re-sorts
//     every per-element array.
// Element sizes are taken from the arrays themselves (sizeof), so the model
// follows a change of type.

#include "solver/world.hpp"

namespace ovaldem::solver {

struct PhaseTraffic {
  double read = 0.0, written = 0.0;  // [bytes per element per step]
  double total() const { return read + written; }
};

struct StepTraffic {
  PhaseTraffic pairs;     // narrow phase and contact law (pair_forces.hpp)
  PhaseTraffic elements;  // per element: pair-force sums, plates, leapfrog (world.cpp, leapfrog.hpp)
  PhaseTraffic rebuild;   // neighbour list and spatial re-sort, per step
  double total() const { return pairs.total() + elements.total() + rebuild.total(); }
};

// For `world` as it stands (its pairs, shapes and plates), the list rebuilt
// every `steps_per_rebuild` steps.
StepTraffic step_traffic(const World& world, double steps_per_rebuild);

}  // namespace ovaldem::solver
