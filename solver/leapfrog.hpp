// SPDX-License-Identifier: MIT
#pragma once
// Time integration of a block of elements: leapfrog (central differences),
// v(t + dt/2) = v(t - dt/2) + a(t) dt, x(t + dt) = x(t) + v(t + dt/2) dt,
// with the orientation of ovals turned incrementally. Written as one loop
// without branches, so that it vectorises (for the CPU's instruction set:
// simd.hpp).

#include <cstddef>

#include "solver/particles.hpp"

namespace ovaldem::solver {

constexpr std::size_t kElementBlock = 128;

// Per block, filled by the caller: the force and torque on each element,
// which elements are glued to a plate and that plate's velocity (a glued
// element moves with it and never turns).
struct LeapfrogScratch {
  alignas(64) double fx[kElementBlock], fy[kElementBlock], torque[kElementBlock];  // [N], [N m]
  alignas(64) double glued[kElementBlock];                                         // 1: glued, 0: free
  alignas(64) double plate_vx[kElementBlock], plate_vy[kElementBlock];
};

struct LeapfrogJob {
  Particles& particles;
  const float* x_built;  // positions and angles at the last neighbour-list build
  const float* y_built;
  const float* theta_built;
  double moved_limit2;  // squared displacement from them that makes the list stale [m^2]
  double turn_limit;    // turn of an oval from them that makes it stale [rad]
  double dt, gravity_x, gravity_y;
  double damping;  // viscous damping of the free elements [1/s] (preparation only)
  bool ovals;      // some elements are ovals: keep their pose in step
};

struct LeapfrogResult {
  double checksum = 0.0;  // sum of x + y + omega of the free elements: finite while they are
  bool moved = false;     // some element moved beyond the neighbour list's limit
};

// Elements [begin, end), end - begin <= kElementBlock, their forces in scratch.
LeapfrogResult leapfrog_block(const LeapfrogJob& job, std::size_t begin, std::size_t end,
                              const LeapfrogScratch& scratch);

}  // namespace ovaldem::solver
