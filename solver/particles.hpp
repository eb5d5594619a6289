// SPDX-License-Identifier: MIT
#pragma once
// Particle state as a structure of arrays: what the contact
// loop and the integrator touch every step is contiguous. The forces of a
// step are not state: they live in the step's own buffers (world.hpp,
// StepRequest::net_forces).
//
// Units SI, 2D per unit thickness: a particle is a cylinder `thickness` long
// out of plane, so its mass is rho * area * thickness and every force is a
// force on that length (docs/model.md).
//
// Every element is an ellipse with semi-axes a >= b; a disk is a == b. The
// auxiliary circle of the paper (section 2) is the circle of radius a.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ovaldem::solver {

enum Layer : std::uint8_t { kFree = 0, kBottomLayer = 1, kTopLayer = 2 };

// The shape matrix M = R diag(a^2, b^2) R^T of an ellipse whose long axis
// points along the unit vector (c, s).
struct ShapeMatrix {
  double m11, m12, m22;
};
inline ShapeMatrix shape_matrix(double a2, double b2, double c, double s) {
  return {a2 * c * c + b2 * s * s, (a2 - b2) * c * s, a2 * s * s + b2 * c * c};
}

struct Particles {
  // Stable identity: contact history is keyed by it, never by array slot.
  std::vector<std::int32_t> id;

  // Kinematics. Velocities are leapfrog half-step values v(t - dt/2).
  std::vector<double> x, y, theta;  // centre [m], orientation of the long axis [rad]
  // Periodic image: the unwrapped centre is x + image * width (LAMMPS-style
  // image flags, counted when the neighbour list wraps x into the cell).
  std::vector<std::int32_t> image;
  std::vector<double> vx, vy, omega;  // [m/s], [rad/s]

  // Inertia. inv_mass == 0 or inv_inertia == 0 lock translation or rotation.
  std::vector<double> mass, inertia;
  std::vector<double> inv_mass, inv_inertia;

  // Rough boundary layers (docs/model.md): an element glued to a
  // plate moves rigidly with it and does not turn. 0: free, else the Layer.
  std::vector<std::uint8_t> layer;

  // Shape.
  std::vector<double> semi_major, semi_minor;  // a >= b [m]
  // Orientation cache kept in step with theta, so that the inner loop needs no
  // trigonometry: (cos, sin) of theta and the shape matrix
  // M = R diag(a^2, b^2) R^T, whose quadratic form n^T M n is the squared
  // support half-width of the ellipse in direction n.
  std::vector<double> cos_t, sin_t;
  std::vector<double> m11, m12, m22;

  std::size_t size() const { return x.size(); }

  // Calls f(array) for every per-element array, in declaration order: the
  // one list that state files and the spatial reordering go through.
  template <class F>
  void for_each_array(F&& f) {
    visit_arrays(*this, f);
  }
  template <class F>
  void for_each_array(F&& f) const {
    visit_arrays(*this, f);
  }

  // Append an ellipse with semi-axes a >= b (a == b: a disk) of density rho
  // [kg/m^3] and out-of-plane thickness [m]. Returns its index.
  std::size_t add(double x, double y, double theta, double a, double b, double rho, double thickness);

  // Recompute cos_t, sin_t and the shape matrix of particle i from theta.
  void refresh_orientation(std::size_t i);
  // Set the cache of particle i to the long-axis direction (c, s), a unit
  // vector, without touching theta (the integrator rotates it incrementally).
  void set_pose(std::size_t i, double c, double s);

  // Which shapes the assembly holds: disks only (the solver runs its
  // closed-form disk kernels only), ovals only, or both (the ellipse kernels,
  // and the closed form for each pair of two disks).
  enum class Shapes { kDisks, kOvals, kMixed };
  Shapes shapes() const;
  bool all_disks() const;  // (stops at the first oval: the rebuild asks it)

 private:
  template <class Self, class F>
  static void visit_arrays(Self& p, F& f) {
    f(p.id);
    f(p.x);
    f(p.y);
    f(p.theta);
    f(p.image);
    f(p.vx);
    f(p.vy);
    f(p.omega);
    f(p.mass);
    f(p.inertia);
    f(p.inv_mass);
    f(p.inv_inertia);
    f(p.layer);
    f(p.semi_major);
    f(p.semi_minor);
    f(p.cos_t);
    f(p.sin_t);
    f(p.m11);
    f(p.m12);
    f(p.m22);
  }
};

}  // namespace ovaldem::solver
