// SPDX-License-Identifier: MIT
#include "solver/plate.hpp"

#include <algorithm>

namespace ovaldem::solver {

void Plate::advance(int side, double dt, double area) {
  if (drive == PlateDrive::kFixed) {
    vx = vy = 0.0;
    return;
  }
  if (drive == PlateDrive::kStress) {
    const double stress = side * fy / area;
    const double speed = std::clamp(servo_gain * (target_stress - stress), -max_speed, max_speed);
    vy = -side * speed;  // towards the specimen while the stress is low
  }
  x += vx * dt;
  y += vy * dt;
}

}  // namespace ovaldem::solver
