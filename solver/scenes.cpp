// SPDX-License-Identifier: MIT
#include "solver/scenes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "solver/measures.hpp"
#include "solver/random.hpp"

namespace ovaldem::solver {

namespace {

constexpr double kCloudSpeed = 0.025;  // the largest random horizontal speed in the cloud [m/s]

// The square lattice: a site per element, spaced by the largest long axis.
Particles lattice_cloud(const WorldParams& params, const AssemblySpec& spec, Random& rng) {
  const double sq = std::sqrt(spec.flatness);
  const double a_max = 0.5 * spec.d_max / sq;
  const double spacing = 2.0 * a_max * 1.05;  // auxiliary circles never touch
  const int columns = static_cast<int>(std::floor(params.width / spacing));
  if (columns < 1) throw std::invalid_argument("cell narrower than one element");
  const double pitch = params.width / columns;
  Particles p;
  for (int k = 0; k < spec.count; ++k) {
    const double d = rng.uniform(spec.d_min, spec.d_max);
    const double a = 0.5 * d / sq, b = 0.5 * d * sq;
    const int row = k / columns, col = k % columns;
    const double room = 0.5 * (pitch - 2.0 * a);  // free play inside the site
    const double x = (col + 0.5) * pitch + rng.uniform(-room, room);
    const double y = (row + 0.5) * spacing;
    const double theta = spec.flatness < 1.0 ? rng.uniform(0.0, std::numbers::pi) : 0.0;
    const std::size_t i = p.add(x, y, theta, a, b, params.density, params.thickness);
    p.vx[i] = rng.uniform(-kCloudSpeed, kCloudSpeed);
  }
  return p;
}

// Packed rows: each element takes the width of its own bounding box at its
// angle, plus a clearance of 5% of the smallest diameter on each side; a
// row is as tall as its tallest box. A row's slack is shared among its gaps
// (no column of holes where the rows end) and the row is shifted by a
// random fraction of the cell (no column where they begin).
Particles row_cloud(const WorldParams& params, const AssemblySpec& spec, Random& rng) {
  const double sq = std::sqrt(spec.flatness);
  const double clearance = 0.05 * spec.d_min;
  if (spec.d_max / sq + 2.0 * clearance > params.width) throw std::invalid_argument("cell narrower than one element");
  struct Pending {
    double a, b, theta, half_w, vx;
  };
  Particles p;
  std::vector<Pending> row;
  double row_width = 0.0, row_height = 0.0, row_base = 0.0;
  auto lay_row = [&] {
    const double spread = (params.width - row_width) / static_cast<double>(row.size());
    const double shift = rng.uniform(0.0, params.width);
    double x = 0.0;
    for (const Pending& e : row) {
      x += e.half_w + clearance + 0.5 * spread;
      const double at = std::fmod(x + shift, params.width);
      const std::size_t i = p.add(at, row_base + 0.5 * row_height, e.theta, e.a, e.b, params.density, params.thickness);
      p.vx[i] = e.vx;
      x += e.half_w + clearance + 0.5 * spread;
    }
    row_base += row_height;
    row.clear();
    row_width = row_height = 0.0;
  };
  for (int k = 0; k < spec.count; ++k) {
    const double d = rng.uniform(spec.d_min, spec.d_max);
    const double a = 0.5 * d / sq, b = 0.5 * d * sq;
    const double theta = spec.flatness < 1.0 ? rng.uniform(0.0, std::numbers::pi) : 0.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const double half_w = std::sqrt(a * a * c * c + b * b * s * s);
    const double half_h = std::sqrt(a * a * s * s + b * b * c * c);
    const double vx = rng.uniform(-kCloudSpeed, kCloudSpeed);
    const double width = 2.0 * (half_w + clearance);
    if (row_width + width > params.width) lay_row();
    row.push_back({a, b, theta, half_w, vx});
    row_width += width;
    row_height = std::max(row_height, 2.0 * (half_h + clearance));
  }
  if (!row.empty()) lay_row();
  return p;
}

}  // namespace

World make_free_fall(const WorldParams& params, const AssemblySpec& spec) {
  if (spec.count <= 0) throw std::invalid_argument("element count must be > 0");
  if (!(spec.d_min > 0.0) || !(spec.d_max >= spec.d_min))
    throw std::invalid_argument("element diameters need 0 < d_min <= d_max");
  if (!(spec.flatness > 0.0) || spec.flatness > 1.0) throw std::invalid_argument("flatness ratio must lie in (0, 1]");
  Random rng(spec.seed);
  Particles p =
      spec.cloud == AssemblySpec::Cloud::kRows ? row_cloud(params, spec, rng) : lattice_cloud(params, spec, rng);
  World world(params, std::move(p));
  world.bottom().active = true;
  world.bottom().drive = PlateDrive::kFixed;
  world.bottom().y = 0.0;
  return world;
}

StageMeter::StageMeter(const World& world) : world_(world), rebuilds_at_start_(world.neighbors().rebuild_count()) {}

void StageMeter::sample(long steps) { free_element_steps_ += static_cast<double>(steps) * free_element_count(world_); }

PreparationStage StageMeter::close(std::string name, long steps, std::string ended_by) {
  const std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now();
  const long rebuilds = world_.neighbors().rebuild_count();
  const double element_steps = static_cast<double>(steps) * static_cast<double>(world_.particles().size());
  PreparationStage stage{std::move(name),
                         steps,
                         static_cast<double>(steps) * world_.params().dt,
                         std::chrono::duration<double>(now - start_).count(),
                         std::move(ended_by),
                         rebuilds - rebuilds_at_start_,
                         element_steps > 0.0 ? free_element_steps_ / element_steps : 0.0};
  start_ = now;
  rebuilds_at_start_ = rebuilds;
  free_element_steps_ = 0.0;
  return stage;
}

Settling settle(World& world, double ke_per_element, long max_steps, const std::function<void(double)>& progress,
                double damping) {
  const double threshold = ke_per_element * static_cast<double>(world.particles().size());
  Settling out;
  const char* names[] = {"fall", "landing", "settling"};
  const char* ends[] = {"the settling energy fell below half its peak",
                        "the settling energy fell below 100 times the criterion (landed)",
                        "the settling energy fell below preparation.settled_ke_per_element per element"};
  std::size_t stage = 0;
  long stage_start = 0;
  StageMeter meter(world);
  auto close_stage = [&](const std::string& ended_by) {
    out.stages.push_back(meter.close(names[stage], out.steps - stage_start, ended_by));
    ++stage;
    stage_start = out.steps;
  };
  double peak = 0.0;
  while (out.steps < max_steps) {
    const long chunk = std::min<long>(1000, max_steps - out.steps);
    world.run(chunk);
    out.steps += chunk;
    meter.sample(chunk);
    if (progress) progress(static_cast<double>(out.steps) / static_cast<double>(max_steps));
    const double moving = settling_energy(std::as_const(world).particles());
    peak = std::max(peak, moving);
    if (stage == 0 && moving < 0.5 * peak) close_stage(ends[0]);
    if (stage == 1 && moving < 100.0 * threshold) close_stage(ends[1]);
    const bool settled = out.steps >= 20000 && moving < threshold;
    if (stage == 2 && settled) close_stage(ends[2]);
    if (settled) break;
    if (damping > 0.0 && moving < 100.0 * threshold) world.set_damping(damping);
  }
  // A stage the loop left open ran out of time (or was skipped: a bed at
  // rest from the start passes its criteria in one check).
  while (stage < 3) close_stage(out.steps >= max_steps ? "preparation.max_time" : ends[stage]);
  world.set_damping(0.0);
  return out;
}

}  // namespace ovaldem::solver
