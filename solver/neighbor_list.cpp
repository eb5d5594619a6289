// SPDX-License-Identifier: MIT
#include "solver/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "solver/spatial_order.hpp"
#include "solver/thread_pool.hpp"

namespace ovaldem::solver {

namespace {

// How far turning by one radian moves the support line of an ellipse
// (the largest |ds/dtheta| of its support half-width s, (a^2 - b^2)/(2b)).
double turn_reach(double a, double b) { return (a * a - b * b) / (2.0 * b); }

}  // namespace

void ContactPairs::clear() {
  for_each_array([this](auto array) { (this->*array).clear(); });
}

void ContactPairs::append(const ContactPairs& more) {
  for_each_array(
      [&](auto array) { (this->*array).insert((this->*array).end(), (more.*array).begin(), (more.*array).end()); });
}

void ContactPairs::put_touching_first(ThreadPool& pool) {
  const auto blocks = static_cast<int>((size() + kPairBlock - 1) / kPairBlock);
  // Block by block, each array through a buffer of one block: no copy of
  // the whole list, and the blocks are independent, so they run on the
  // pool's threads (a serial permutation of whole copies was 1.4% of a
  // step on two threads at 10^5 elements).
  pool.for_blocks(blocks, [this](int block, int) {
    const std::size_t b = static_cast<std::size_t>(block) * kPairBlock;
    const std::size_t n = std::min(kPairBlock, size() - b);
    static_assert(kPairBlock <= 256, "a block's order is kept in bytes");
    std::uint8_t order[kPairBlock];
    std::size_t placed = 0;
    for (int part = 1; part >= 0; --part)
      for (std::size_t k = 0; k < n; ++k)
        if (touching[b + k] == part) order[placed++] = static_cast<std::uint8_t>(k);
    auto permute = [&](auto& v) {
      if (v.empty()) return;
      std::remove_reference_t<decltype(v[0])> was[kPairBlock];
      std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(b), n, was);
      for (std::size_t k = 0; k < n; ++k) v[b + k] = was[order[k]];
    };
    for_each_array([&](auto array) { permute(this->*array); });
  });
}

void ContactPairs::push(std::int32_t a, std::int32_t b, std::int8_t wrap_ab, double spring_ab,
                        const ContactWarmStart& warm_ab, bool touching_ab, double rolling_ab) {
  i.push_back(a);
  j.push_back(b);
  wrap.push_back(wrap_ab);
  spring.push_back(spring_ab);
  touching.push_back(touching_ab ? 1 : 0);
  if (keeps_rolling) rolling.push_back(rolling_ab);
  if (!keeps_warm) return;
  warm_nx.push_back(warm_ab.nx);
  warm_ny.push_back(warm_ab.ny);
  warm_inv_sa.push_back(warm_ab.inv_sa);
  warm_inv_sb.push_back(warm_ab.inv_sb);
  warm_inv_g2.push_back(warm_ab.inv_g2);
}

NeighborList::NeighborList(double skin, double width) : skin_(skin), width_(width) {
  if (!(skin > 0.0)) throw std::invalid_argument("neighbour skin must be > 0 m");
  if (!(width > 0.0)) throw std::invalid_argument("cell width must be > 0 m");
}

bool NeighborList::stale(const Particles& p) const {
  if (x_built_.size() != p.size() || theta_built_.size() != p.size()) return true;
  const double limit2 = moved_check_ * moved_check_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x_built_[i], dy = p.y[i] - y_built_[i];
    if (dx * dx + dy * dy > limit2) return true;
    if (p.semi_major[i] != p.semi_minor[i] && std::abs(p.theta[i] - theta_built_[i]) > turn_check_) return true;
  }
  return false;
}

// Rounding to float moves a value v by at most |v| 2^-24; 2^-23 of the
// largest stored value bounds it with room to spare, and sqrt(2) of that
// the displacement (both coordinates).
void NeighborList::set_checks() {
  constexpr double kRounding = 0x1p-23;
  double largest = 0.0, turned = 0.0;
  for (std::size_t i = 0; i < x_built_.size(); ++i)
    largest =
        std::max({largest, std::abs(static_cast<double>(x_built_[i])), std::abs(static_cast<double>(y_built_[i]))});
  for (const float t : theta_built_) turned = std::max(turned, std::abs(static_cast<double>(t)));
  moved_check_ = std::max(0.0, 0.5 * skin_ - std::sqrt(2.0) * kRounding * largest);
  turn_check_ = std::max(0.0, turn_limit_ - kRounding * turned);
}

// The pairs that were touching, with their springs and warm starts, by the
// lower id of each (ids are 0 .. N-1, World::index_ids): what the new list's
// pairs take over.
void NeighborList::keep_touching_history(const Particles& p) {
  const std::size_t n = p.size();
  for (const std::int32_t id : p.id)  // (consider() indexes history_start_ by them)
    if (id < 0 || static_cast<std::size_t>(id) >= n) throw std::invalid_argument("element ids must be 0 .. N-1");
  history_start_.assign(n + 1, 0);
  std::size_t kept = 0;
  auto ids = [&](std::size_t k) {
    const std::int32_t a = p.id[static_cast<std::size_t>(pairs_.i[k])], b = p.id[static_cast<std::size_t>(pairs_.j[k])];
    return std::pair<std::int32_t, std::int32_t>{std::min(a, b), std::max(a, b)};
  };
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k]) {
      ++history_start_[static_cast<std::size_t>(ids(k).first) + 1];
      ++kept;
    }
  for (std::size_t e = 0; e < n; ++e) history_start_[e + 1] += history_start_[e];
  history_.resize(kept);
  history_warm_.resize(pairs_.keeps_warm ? kept : 0);
  history_rolling_.resize(pairs_.keeps_rolling ? kept : 0);
  // Filled in pair order, each id's next entry at history_start_[lo], which
  // the fill moves to where id lo + 1's entries begin; shifted back after.
  std::int32_t w = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    if (pairs_.touching[k]) {
      const auto [lo, hi] = ids(k);
      history_[static_cast<std::size_t>(history_start_[static_cast<std::size_t>(lo)]++)] = {hi, w, pairs_.spring[k]};
      if (pairs_.keeps_warm) history_warm_[static_cast<std::size_t>(w)] = pairs_.warm(k);
      if (pairs_.keeps_rolling) history_rolling_[static_cast<std::size_t>(w)] = pairs_.rolling[k];
      ++w;
    }
  std::copy_backward(history_start_.begin(), history_start_.end() - 1, history_start_.end());
  history_start_[0] = 0;
}

// Counting sort of particles into cells: deterministic order. cell_items_
// holds the slots of each cell in increasing order, cell_of_ each
// element's cell.
void NeighborList::bin_elements(const Particles& p, const CellGrid& g) {
  const std::size_t n = p.size();
  const std::size_t ncells = static_cast<std::size_t>(g.ncx) * static_cast<std::size_t>(g.ncy);
  std::vector<std::int32_t>& cell_of = cell_of_;
  cell_of.resize(n);
  cell_start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = std::min(g.ncx - 1, static_cast<int>(p.x[i] / g.cell_w));
    const int cy = std::min(g.ncy - 1, static_cast<int>((p.y[i] - g.y_min) / g.range));
    cell_of[i] = cy * g.ncx + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    cell_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<std::int32_t>(i);
}

// A candidate pair: kept when the two may touch before the next rebuild,
// with its history if it was touching.
void NeighborList::consider(const Particles& p, std::int32_t a, std::int32_t b, ContactPairs& out) const {
  // Canonical order by stable id, so the stored normal keeps its sense.
  if (p.id[static_cast<std::size_t>(a)] > p.id[static_cast<std::size_t>(b)]) std::swap(a, b);
  const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
  double dx = p.x[ub] - p.x[ua];
  const auto wrap = static_cast<std::int8_t>(-std::round(dx / width_));  // minimum image
  dx += wrap * width_;
  const double dy = p.y[ub] - p.y[ua];
  const double reach = p.semi_major[ua] + p.semi_major[ub] + skin_;
  if (dx * dx + dy * dy >= reach * reach) return;
  const double len = std::sqrt(dx * dx + dy * dy);
  const double turns = turn_reach(p.semi_major[ua], p.semi_minor[ua]) + turn_reach(p.semi_major[ub], p.semi_minor[ub]);
  if (turns > 0.0 && len > 0.0) {  // ovals: the gap along the line of centres
    const double ux = dx / len, uy = dy / len;
    auto support = [&](std::size_t e) {
      return std::sqrt(p.m11[e] * ux * ux + 2.0 * p.m12[e] * ux * uy + p.m22[e] * uy * uy);
    };
    if (len - support(ua) - support(ub) >= skin_ + turns * turn_limit_) return;
  }
  const ContactWarmStart line{len > 0.0 ? dx / len : 1.0, len > 0.0 ? dy / len : 0.0};
  const auto lo = static_cast<std::size_t>(p.id[ua]);  // (the lower id: a and b are in id order)
  const std::int32_t hi = p.id[ub];
  for (std::int32_t t = history_start_[lo]; t < history_start_[lo + 1]; ++t) {
    const History& h = history_[static_cast<std::size_t>(t)];
    if (h.partner != hi) continue;
    const auto kept = static_cast<std::size_t>(h.pair);
    const ContactWarmStart warm = out.keeps_warm ? history_warm_[kept] : line;
    out.push(a, b, wrap, h.spring, warm, true, out.keeps_rolling ? history_rolling_[kept] : 0.0);
    return;
  }
  out.push(a, b, wrap, 0.0, line, false);
}

// Elements [begin, end) one by one in slot order, so that the pairs follow
// the elements: the later elements of its own cell, then all of the east
// cell and of the three cells above (a half stencil: every pair once).
void NeighborList::find_pairs_of(const Particles& p, const CellGrid& g, std::size_t begin, std::size_t end,
                                 ContactPairs& out) const {
  static constexpr int kStencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (std::size_t a = begin; a < end; ++a) {
    const int c = cell_of_[a];
    const int cx = c % g.ncx, cy = c / g.ncx;
    const auto sa = static_cast<std::int32_t>(a);
    for (std::int32_t t = cell_start_[static_cast<std::size_t>(c)]; t < cell_start_[static_cast<std::size_t>(c) + 1];
         ++t) {
      const std::int32_t b = cell_items_[static_cast<std::size_t>(t)];
      if (b > sa) consider(p, sa, b, out);
    }
    for (const auto& d : kStencil) {
      const int ny = cy + d[1];
      if (ny >= g.ncy) continue;
      const int nx = (cx + d[0] + g.ncx) % g.ncx;
      const std::size_t o = static_cast<std::size_t>(ny * g.ncx + nx);
      for (std::int32_t t = cell_start_[o]; t < cell_start_[o + 1]; ++t)
        consider(p, sa, cell_items_[static_cast<std::size_t>(t)], out);
    }
  }
}

// Thread t searches the t-th of T contiguous ranges of elements; the lists
// joined in thread order are the list of one search over all elements.
void NeighborList::find_pairs(const Particles& p, const CellGrid& g, ThreadPool& pool) {
  const int threads = pool.threads();
  found_.resize(static_cast<std::size_t>(threads - 1));
  const std::size_t n = p.size();
  pool.for_blocks(threads, [&](int t, int) {
    const std::size_t begin = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
    const std::size_t end = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(threads);
    ContactPairs& out = t == 0 ? pairs_ : found_[static_cast<std::size_t>(t - 1)].pairs;
    if (t > 0) {
      out.clear();
      out.keeps_warm = pairs_.keeps_warm;
      out.keeps_rolling = pairs_.keeps_rolling;
    }
    find_pairs_of(p, g, begin, end, out);
  });
  for (const Found& more : found_) pairs_.append(more.pairs);
  pairs_.put_touching_first(pool);
}

void NeighborList::rebuild(Particles& p, ThreadPool& pool, std::vector<std::int32_t>* order) {
  ++rebuilds_;
  const std::size_t n = p.size();
  keep_touching_history(p);
  pairs_.clear();
  pairs_.keeps_warm = !p.all_disks();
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
  if (order) {
    *order = morton_order(p, range);
    apply_order(p, *order);
  }
  x_built_.assign(p.x.begin(), p.x.end());
  y_built_.assign(p.y.begin(), p.y.end());
  assume_built_angles(p);
  const CellGrid grid{ncx, static_cast<int>(std::floor((y_max - y_min) / range)) + 1, width_ / ncx, y_min, range};
  bin_elements(p, grid);
  find_pairs(p, grid, pool);
}

void NeighborList::keep_rolling(bool on) {
  pairs_.keeps_rolling = on;
  if (on)
    pairs_.rolling.resize(pairs_.size(), 0.0);
  else
    pairs_.rolling.clear();
}

void NeighborList::assume_built_angles(const Particles& p) {
  theta_built_.assign(p.theta.begin(), p.theta.end());
  double reach_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    reach_max = std::max(reach_max, turn_reach(p.semi_major[i], p.semi_minor[i]));
  // Turning may close as much of a gap as moving: skin/2 for both together.
  turn_limit_ = reach_max > 0.0 ? skin_ / (4.0 * reach_max) : std::numeric_limits<double>::infinity();
  set_checks();
}

std::size_t ContactPairs::bytes() const {
  std::size_t held = 0;
  for_each_array([&](auto array) { held += (this->*array).capacity() * sizeof((this->*array)[0]); });
  return held;
}

std::size_t NeighborList::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t found = 0;
  for (const Found& f : found_) found += f.pairs.bytes();
  return pairs_.bytes() + found + cap(history_warm_) + cap(history_rolling_) + cap(x_built_) + cap(y_built_) +
         cap(theta_built_) + cap(cell_of_) + cap(cell_start_) + cap(cell_items_) + cap(history_) + cap(history_start_);
}

}  // namespace ovaldem::solver
