// SPDX-License-Identifier: MIT
#include "export/fields.hpp"

#include <cmath>

namespace ovaldem::exports {

namespace {

FieldValue scalar(double v) { return {{v, 0.0, 0.0, 0.0}}; }
FieldValue vector(double x, double y) { return {{x, y, 0.0, 0.0}}; }
FieldValue tensor(double xx, double yy, double xy, double zz) { return {{xx, yy, xy, zz}}; }

const solver::Contact& contact(const solver::Snapshot& s, std::size_t k) { return s.network.contacts[k]; }

}  // namespace

std::vector<std::string> component_suffixes(FieldKind kind) {
  if (kind == FieldKind::kVector) return {"_x", "_y"};
  if (kind == FieldKind::kTensor) return {"_xx", "_yy", "_xy"};
  return {""};
}

const std::vector<Field>& element_fields() {
  using K = FieldKind;
  static const std::vector<Field> fields = {
      {"id", K::kInteger, "", "stable element id",
       [](const solver::Snapshot&, std::size_t i) { return scalar(double(i)); }},
      {"layer", K::kInteger, "", "0 free, 1 glued to the bottom plate, 2 to the top",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.layer[i]); }},
      {"semi_major", K::kScalar, "m", "semi-axis a",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.a[i]); }},
      {"semi_minor", K::kScalar, "m", "semi-axis b",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.b[i]); }},
      {"angle", K::kScalar, "rad", "long axis from x, anticlockwise",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.theta[i]); }},
      // R diag(a, b, b) R^T: a unit sphere scaled by it is the element, so
      // ParaView's Tensor Glyph (sphere of diameter 1, scale factor 2) draws it.
      {"shape", K::kTensor, "m", "R diag(a, b) R^T, zz = b",
       [](const solver::Snapshot& s, std::size_t i) {
         const double c = std::cos(s.theta[i]), n = std::sin(s.theta[i]), a = s.a[i], b = s.b[i];
         return tensor(a * c * c + b * n * n, a * n * n + b * c * c, (a - b) * c * n, b);
       }},
      {"velocity", K::kVector, "m/s", "leapfrog half-step velocity",
       [](const solver::Snapshot& s, std::size_t i) { return vector(s.vx[i], s.vy[i]); }},
      {"angular_velocity", K::kScalar, "rad/s", "anticlockwise",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.omega[i]); }},
      {"displacement", K::kVector, "m", "since the start of shear",
       [](const solver::Snapshot& s, std::size_t i) { return vector(s.ux[i], s.uy[i]); }},
      {"rotation", K::kScalar, "rad", "since the start of shear",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.rotation[i]); }},
      {"coordination", K::kInteger, "", "element contacts",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.coordination[i]); }},
      {"contact_force", K::kVector, "N", "net force of its contacts (pairs and plates)",
       [](const solver::Snapshot& s, std::size_t i) { return vector(s.network.fx[i], s.network.fy[i]); }},
      {"force", K::kScalar, "N", "largest contact force |f| on it",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.network.force[i]); }},
      {"stress", K::kTensor, "Pa", "Love-Weber stress of the element, compressive positive",
       [](const solver::Snapshot& s, std::size_t i) {
         const solver::Stress2& t = s.network.stress[i];
         return tensor(t.xx, t.yy, t.xy, 0.0);
       }},
      {"mean_stress", K::kScalar, "Pa", "(sxx + syy) / 2",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.network.stress[i].mean()); }},
      {"deviatoric_stress", K::kScalar, "Pa", "radius of Mohr's circle",
       [](const solver::Snapshot& s, std::size_t i) { return scalar(s.network.stress[i].deviatoric()); }},
  };
  return fields;
}

const std::vector<Field>& contact_fields() {
  using K = FieldKind;
  static const std::vector<Field> fields = {
      {"i", K::kInteger, "", "element id",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).i); }},
      {"j", K::kInteger, "", "element id; -1 the bottom plate, -2 the top",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).j); }},
      {"periodic", K::kInteger, "", "1: j's image across the periodic boundary",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).shift != 0.0 ? 1 : 0); }},
      {"normal_force", K::kScalar, "N", "pushes the two apart",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).fn); }},
      {"tangential_force", K::kScalar, "N", "on i, along (-ny, nx)",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).ft); }},
      {"force", K::kVector, "N", "on i (on j: the opposite)",
       [](const solver::Snapshot& s, std::size_t k) { return vector(contact(s, k).fx, contact(s, k).fy); }},
      {"normal", K::kVector, "", "unit normal from i towards j",
       [](const solver::Snapshot& s, std::size_t k) { return vector(contact(s, k).nx, contact(s, k).ny); }},
      {"point", K::kVector, "m", "contact point (in i's frame: may lie outside the cell)",
       [](const solver::Snapshot& s, std::size_t k) { return vector(contact(s, k).x, contact(s, k).y); }},
      {"overlap", K::kScalar, "m", "",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).overlap); }},
      {"rolling_torque", K::kScalar, "N m", "of the rolling resistance, on i (on j: the opposite); 0 without one",
       [](const solver::Snapshot& s, std::size_t k) { return scalar(contact(s, k).rolling_torque); }},
  };
  return fields;
}

}  // namespace ovaldem::exports
