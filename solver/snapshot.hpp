// SPDX-License-Identifier: MIT
#pragma once
// An immutable copy of what a frame needs: the solver's only product for
// renderers and writers (docs/ARCHITECTURE.md "Layout"). No GL, PNG or FFmpeg here.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/contact_network.hpp"
#include "solver/shear_test.hpp"
#include "solver/world.hpp"

namespace ovaldem::solver {

// The strain window an incremental snapshot's displacements span: from the
// state `start_name` (step0, gamma0) to the snapshot itself (`end_name`).
struct StrainWindow {
  double strain = 0.0;  // the window asked for
  long step0 = 0;
  double gamma0 = 0.0;
  double top_dx = 0.0;  // the top plate's displacement over the window [m]
  std::string start_name, end_name;
};

struct Snapshot {
  std::string case_name;
  long step = 0;
  double time = 0.0, gamma = 0.0;
  double tau = 0.0, sigma_v = 0.0;     // load on the top boundary [Pa] (last step)
  double width = 0.0;                  // periodic cell [m]
  double y_bottom = 0.0, y_top = 0.0;  // plate heights [m]
  bool has_top = false;
  // Per element: centre (x in [0, width)), long-axis angle, semi-axes.
  std::vector<double> x, y, theta, a, b;
  // Since the reference state (start of shear); zero without one.
  std::vector<double> ux, uy, rotation;
  std::vector<double> vx, vy, omega;  // [m/s], [rad/s] (leapfrog half-step values)
  std::vector<int> coordination;
  std::vector<std::uint8_t> layer;
  bool has_reference = false;
  double top_x = 0.0;  // the top plate's horizontal displacement since the reference [m]
  // An incremental snapshot (analysis/strain_window.hpp) counts ux, uy and
  // rotation from the start of its window instead.
  std::optional<StrainWindow> window;
  // The contacts, forces and element stresses at these positions; empty for
  // a snapshot made without a world (tests' synthetic cells).
  ContactNetwork network;

  std::size_t size() const { return x.size(); }
};

Snapshot make_snapshot(const World& world, const ShearState* reference, const std::string& case_name);

}  // namespace ovaldem::solver
