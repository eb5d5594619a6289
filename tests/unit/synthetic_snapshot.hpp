// SPDX-License-Identifier: MIT
#pragma once
// Synthetic snapshots for the renderer tests: elements at chosen places with
// a chosen horizontal displacement, in a cell of chosen size.

#include <string>

#include "solver/snapshot.hpp"

namespace ovaldem::test {

inline solver::Snapshot empty_cell(double width, double height, const std::string& name) {
  solver::Snapshot s;
  s.case_name = name;
  s.width = width;
  s.y_bottom = 0.0;
  s.y_top = height;
  s.has_top = true;
  s.has_reference = true;
  return s;
}

inline void add_element(solver::Snapshot& s, double x, double y, double theta, double a, double b, double ux) {
  s.x.push_back(x);
  s.y.push_back(y);
  s.theta.push_back(theta);
  s.a.push_back(a);
  s.b.push_back(b);
  s.ux.push_back(ux);
  s.uy.push_back(0.0);
  s.rotation.push_back(0.0);
  s.vx.push_back(0.0);
  s.vy.push_back(0.0);
  s.omega.push_back(0.0);
  s.coordination.push_back(0);
  s.layer.push_back(0);
}

}  // namespace ovaldem::test
