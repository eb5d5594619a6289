// SPDX-License-Identifier: MIT
#pragma once
// A rigid horizontal plate: an infinite line y = const across the periodic
// cell (the bottom and top of the paper's specimen). It touches particles
// through the same contact law as particle pairs and records the force the
// particles exert on it every step.

#include <cstdint>
#include <vector>

namespace ovaldem::solver {

enum class PlateDrive {
  kFixed,     // does not move
  kVelocity,  // moves with the prescribed (vx, vy)
  kStress,    // servo: vy follows the error in normal stress; vx prescribed
};

struct Plate {
  bool active = false;
  PlateDrive drive = PlateDrive::kFixed;
  double y = 0.0;             // height of the line [m]
  double x = 0.0;             // horizontal travel since creation [m]
  double vx = 0.0, vy = 0.0;  // [m/s]

  // Stress servo (drive == Stress): the plate moves towards the specimen while
  // the normal stress it feels is below target, away from it when above:
  // |vy| = min(max_speed, gain * |sigma - target|).
  double target_stress = 0.0;  // [Pa] compressive positive
  double servo_gain = 0.0;     // [m/(s Pa)]
  double max_speed = 0.0;      // [m/s]

  // Force the particles exerted on the plate line in the last step [N per
  // unit thickness t]; fy > 0 pushes the plate up.
  double fx = 0.0, fy = 0.0;
  int contacts = 0;
  // Force the free particles exerted on the elements glued to this plate
  // (gravity excluded: the layer is driven, not free). The specimen's load
  // on the boundary is (fx + layer_fx, fy + layer_fy).
  double layer_fx = 0.0, layer_fy = 0.0;

  // One step (dt [s]) of its drive: a fixed plate stands, a velocity-driven
  // one moves with (vx, vy), a stress-driven one sets vy from the stress its
  // contacts gave it over `area` (width x thickness) first. `side` is -1 for
  // the bottom plate, +1 for the top.
  void advance(int side, double dt, double area);

  double boundary_fx() const { return fx + layer_fx; }
  double boundary_fy() const { return fy + layer_fy; }

  // Contact history, one entry per particle slot: the tangential spring,
  // whether touching, and where the law resists rolling the rolling spring
  // (rolling_law.hpp; else empty).
  std::vector<double> spring;
  std::vector<std::uint8_t> touching;
  std::vector<double> rolling;
};

}  // namespace ovaldem::solver
