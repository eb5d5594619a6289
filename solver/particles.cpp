// SPDX-License-Identifier: MIT
#include "solver/particles.hpp"

#include <cmath>
#include <numbers>

namespace ovaldem::solver {

std::size_t Particles::add(double px, double py, double angle, double a, double b, double rho, double thickness) {
  const std::size_t i = size();
  id.push_back(static_cast<std::int32_t>(i));
  x.push_back(px);
  y.push_back(py);
  image.push_back(0);
  theta.push_back(angle);
  vx.push_back(0.0);
  vy.push_back(0.0);
  omega.push_back(0.0);
  const double m = rho * std::numbers::pi * a * b * thickness;
  const double inertia_i = m * (a * a + b * b) / 4.0;  // ellipse; disk: m r^2 / 2
  mass.push_back(m);
  inertia.push_back(inertia_i);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / inertia_i);
  layer.push_back(kFree);
  semi_major.push_back(a);
  semi_minor.push_back(b);
  cos_t.push_back(1.0);
  sin_t.push_back(0.0);
  m11.push_back(a * a);
  m12.push_back(0.0);
  m22.push_back(b * b);
  refresh_orientation(i);
  return i;
}

void Particles::refresh_orientation(std::size_t i) { set_pose(i, std::cos(theta[i]), std::sin(theta[i])); }

void Particles::set_pose(std::size_t i, double c, double s) {
  const ShapeMatrix m = shape_matrix(semi_major[i] * semi_major[i], semi_minor[i] * semi_minor[i], c, s);
  cos_t[i] = c;
  sin_t[i] = s;
  m11[i] = m.m11;
  m12[i] = m.m12;
  m22[i] = m.m22;
}

bool Particles::all_disks() const {
  for (std::size_t i = 0; i < size(); ++i)
    if (semi_major[i] != semi_minor[i]) return false;
  return true;
}

Particles::Shapes Particles::shapes() const {
  std::size_t disks = 0;
  for (std::size_t i = 0; i < size(); ++i) disks += semi_major[i] == semi_minor[i] ? 1 : 0;
  return disks == size() ? Shapes::kDisks : disks == 0 ? Shapes::kOvals : Shapes::kMixed;
}

}  // namespace ovaldem::solver
