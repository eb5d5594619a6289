#include "solver/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ovaldem {

namespace {

std::uint64_t pair_key(std::int32_t id_a, std::int32_t id_b) {
  const auto lo = static_cast<std::uint64_t>(std::min(id_a, id_b));
  const auto hi = static_cast<std::uint64_t>(std::max(id_a, id_b));
  return (lo << 32) | hi;
}

struct History {
  std::uint64_t key;
  double spring;
  ContactWarmStart warm;
};

}  // namespace

NeighborList::NeighborList(double skin, double width) : skin_(skin), width_(width) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour skin must be > 0 m");
  if (!(width > 0.0)) throw std::invalid_argument("cell width must be > 0 m");
}

bool NeighborList::stale(const Particles& p) const {
  if (x_built_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x_built_[i];
    const double dy = p.y[i] - y_built_[i];
    if (dx * dx + dy * dy > limit2) return true;
  }
  return false;
}

void NeighborList::rebuild(Particles& p) {
  ++rebuilds_;
  const std::size_t n = p.size();

  // History of the pairs that were touching, sorted by stable-id key.
  std::vector<History> history;
  history.reserve(pairs_.size());
  for (const PairRecord& r : pairs_)
    if (r.touching) history.push_back({pair_key(p.id[r.i], p.id[r.j]), r.spring, r.warm});
  std::sort(history.begin(), history.end(),
            [](const History& a, const History& b) { return a.key < b.key; });
  pairs_.clear();

  x_built_.resize(n);
  y_built_.resize(n);
  if (n == 0) return;

  double a_max = 0.0, y_min = p.y[0], y_max = p.y[0];
  for (std::size_t i = 0; i < n; ++i) {
    const double wraps = std::floor(p.x[i] / width_);  // wrap into [0, width)
    p.x[i] -= width_ * wraps;
    p.image[i] += static_cast<std::int32_t>(wraps);
    if (p.x[i] >= width_) p.x[i] = 0.0;  // guards the rounding edge
    a_max = std::max(a_max, p.semi_major[i]);
    y_min = std::min(y_min, p.y[i]);
    y_max = std::max(y_max, p.y[i]);
    x_built_[i] = p.x[i];
    y_built_[i] = p.y[i];
  }
  if (!std::isfinite(y_min) || !std::isfinite(y_max))
    throw std::runtime_error("numerical blow-up: a particle position is not finite");

  // Cells at least one interaction range wide, so that the 3x3 stencil
  // covers every candidate; at least 3 across so periodic images never
  // reach the same cell twice.
  const double range = 2.0 * a_max + skin_;
  const int ncx = static_cast<int>(std::floor(width_ / range));
  if (ncx < 3) {
    std::ostringstream msg;
    msg << "cell width " << width_ << " m is below 3 interaction ranges (" << 3 * range
        << " m): the periodic cell is too narrow for these elements";
    throw std::invalid_argument(msg.str());
  }
  const double cell_w = width_ / ncx;
  const int ncy = static_cast<int>(std::floor((y_max - y_min) / range)) + 1;
  const std::size_t ncells = static_cast<std::size_t>(ncx) * static_cast<std::size_t>(ncy);

  // Counting sort of particles into cells: deterministic order.
  auto cell_of = [&](std::size_t i) {
    const int cx = std::min(ncx - 1, static_cast<int>(p.x[i] / cell_w));
    const int cy = std::min(ncy - 1, static_cast<int>((p.y[i] - y_min) / range));
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(ncx) + static_cast<std::size_t>(cx);
  };
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of(i) + 1];
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[static_cast<std::size_t>(fill[cell_of(i)]++)] = static_cast<std::int32_t>(i);
  }

  auto consider = [&](std::int32_t a, std::int32_t b) {
    // Canonical order by stable id, so the stored normal keeps its sense.
    if (p.id[a] > p.id[b]) std::swap(a, b);
    double dx = p.x[b] - p.x[a];
    const double shift = -width_ * std::round(dx / width_);  // minimum image
    dx += shift;
    const double dy = p.y[b] - p.y[a];
    const double reach = p.semi_major[a] + p.semi_major[b] + skin_;
    if (dx * dx + dy * dy >= reach * reach) return;
    const double len = std::sqrt(dx * dx + dy * dy);
    PairRecord r{a, b, shift, 0.0, {len > 0.0 ? dx / len : 1.0, len > 0.0 ? dy / len : 0.0}, false};
    const std::uint64_t key = pair_key(p.id[a], p.id[b]);
    auto it = std::lower_bound(history.begin(), history.end(), key,
                               [](const History& h, std::uint64_t k) { return h.key < k; });
    if (it != history.end() && it->key == key) {
      r.spring = it->spring;
      r.warm = it->warm;
      r.touching = true;
    }
    pairs_.push_back(r);
  };

  // Half stencil: own cell, east, and the three cells above.
  static constexpr int kStencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int cy = 0; cy < ncy; ++cy) {
    for (int cx = 0; cx < ncx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy * ncx + cx);
      for (std::int32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
        const std::int32_t a = cell_items_[static_cast<std::size_t>(s)];
        for (std::int32_t t = s + 1; t < cell_start_[c + 1]; ++t)
          consider(a, cell_items_[static_cast<std::size_t>(t)]);
        for (const auto& d : kStencil) {
          const int ny = cy + d[1];
          if (ny >= ncy) continue;
          const int nx = (cx + d[0] + ncx) % ncx;
          const std::size_t o = static_cast<std::size_t>(ny * ncx + nx);
          for (std::int32_t t = cell_start_[o]; t < cell_start_[o + 1]; ++t)
            consider(a, cell_items_[static_cast<std::size_t>(t)]);
        }
      }
    }
  }
}

}  // namespace ovaldem
