// SPDX-License-Identifier: MIT
#include "solver/pair_results.hpp"

namespace ovaldem::solver {

void PairForces::resize(std::size_t pairs) {
  fx.resize(pairs + 1);
  fy.resize(pairs + 1);
  torque.resize(2 * pairs + 1);
  fx[pairs] = fy[pairs] = torque[2 * pairs] = 0.0;
}

void PairGeometry::resize(std::size_t pairs) {
  for (std::vector<double>* v : {&overlap, &nx, &ny, &ax, &ay, &bx, &by}) v->resize(pairs);
}

}  // namespace ovaldem::solver
