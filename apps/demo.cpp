#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/commands.hpp"
#include "solver/measures.hpp"
#include "solver/scenes.hpp"

namespace ovaldem::app {

int run_demo(const DemoOptions& options) {
  WorldParams params;  // paper Table 1, 8 cm periodic cell, 1 g
  AssemblySpec spec;
  spec.count = options.count;
  spec.seed = options.seed;

  const auto start = std::chrono::steady_clock::now();
  World world = make_free_fall(params, spec);
  const long max_steps = std::lround(options.max_time / params.dt);
  std::printf("ovaldem demo: free fall of %d disks (d %.1f-%.1f mm) into an %.0f mm periodic cell\n",
              spec.count, spec.d_min * 1e3, spec.d_max * 1e3, params.width * 1e3);
  std::printf("  dt = %.3g s (critical %.3g s), up to %ld steps\n", params.dt, world.critical_dt(),
              max_steps);
  std::fflush(stdout);
  const long steps = settle(world, options.settled_ke, max_steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const Particles& p = world.particles();
  const double d_mean = 0.5 * (spec.d_min + spec.d_max);
  const double surface = surface_height(p, params.width, 10);
  // Packing measured away from the plate and the loose surface layer.
  const double lo = 2.0 * d_mean, hi = surface - 2.0 * d_mean;
  const double phi = packing_fraction(p, params.width, lo, hi);
  const double ke = kinetic_energy(p) / static_cast<double>(p.size());
  std::printf("  settled after %ld steps (%.3f s simulated): KE per element %.3g J%s\n", steps,
              world.time(), ke, ke < options.settled_ke ? "" : " (time limit reached first)");
  std::printf("  bed height        %.2f mm\n", surface * 1e3);
  std::printf("  packing fraction  %.4f (void ratio %.4f) in %.1f < y < %.1f mm\n", phi,
              (1.0 - phi) / phi, lo * 1e3, hi * 1e3);
  std::printf("  coordination      %.3f contacts per element\n", coordination_number(world));
  std::printf("  bottom plate load %.4g N (weight %.4g N)\n", -world.bottom().fy,
              [&] { double m = 0; for (double mi : p.mass) m += mi; return m * 9.81; }());
  std::printf("  wall time         %.2f s (%.1f million particle-steps/s)\n", wall,
              static_cast<double>(steps) * p.size() / wall / 1e6);
  return 0;
}

}  // namespace ovaldem::app
