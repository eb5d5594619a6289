// SPDX-License-Identifier: MIT
#pragma once
// Spatial order of the elements: slots sorted along a Morton (Z-order) curve
// through the cells of the broad phase, so that elements near each other in
// space are near each other in memory and the cost per element of a step
// stays flat as specimens grow past the caches (a million elements).
// Stable ids (Particles::id) keep the contact history and every output
// independent of where an element is stored.

#include <cstdint>
#include <vector>

#include "solver/particles.hpp"

namespace ovaldem::solver {

// The new order of the slots: order[s] is the old slot that goes to slot s.
// Cells are squares of side `cell` [m] from x = 0 and the lowest centre;
// within a cell the old order is kept, so the result is deterministic.
std::vector<std::int32_t> morton_order(const Particles& p, double cell);

// v[s] <- v[order[s]] for every s.
template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::int32_t>& order) {
  std::vector<T> moved(order.size());
  for (std::size_t s = 0; s < order.size(); ++s) moved[s] = v[static_cast<std::size_t>(order[s])];
  v.swap(moved);
}

// Every per-element array of p.
void apply_order(Particles& p, const std::vector<std::int32_t>& order);

}  // namespace ovaldem::solver
