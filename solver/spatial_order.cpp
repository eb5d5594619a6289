// SPDX-License-Identifier: MIT
#include "solver/spatial_order.hpp"

#include <algorithm>
#include <cmath>

namespace ovaldem::solver {

namespace {

// The bits of v spread to the even bit positions of a 64-bit word.
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

}  // namespace

std::vector<std::int32_t> morton_order(const Particles& p, double cell) {
  const std::size_t n = p.size();
  double y_min = n ? p.y[0] : 0.0;
  for (double y : p.y) y_min = std::min(y_min, y);
  struct Key {
    std::uint64_t code;
    std::int32_t slot;
  };
  std::vector<Key> keys(n);
  auto index = [cell](double offset) {  // clamped: a stray element cannot overflow it
    return static_cast<std::uint32_t>(std::clamp(std::floor(offset / cell), 0.0, 4294967295.0));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t cx = index(p.x[i]), cy = index(p.y[i] - y_min);
    keys[i] = {spread_bits(cx) | (spread_bits(cy) << 1), static_cast<std::int32_t>(i)};
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& a, const Key& b) { return a.code != b.code ? a.code < b.code : a.slot < b.slot; });
  std::vector<std::int32_t> order(n);
  for (std::size_t s = 0; s < n; ++s) order[s] = keys[s].slot;
  return order;
}

void apply_order(Particles& p, const std::vector<std::int32_t>& order) {
  p.for_each_array([&](auto& v) { apply_order(v, order); });
}

}  // namespace ovaldem::solver
