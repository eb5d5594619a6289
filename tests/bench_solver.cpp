// Solver throughput in particle-steps per second (items_per_second), on the
// paper's workload: 1000 elements, d 2.4-3.6 mm, 8 cm periodic cell, Table 1,
// as disks and as the paper's ovals (flatness 0.5).
//   SettledBed : stepping a bed at rest under gravity (after free fall)
//   FreeFall   : the LAMMPS peer's deposition stage (peers/lammps/in.deposit:
//                200,000 steps from the lattice), comparable side by side.
// Not part of ctest. Run: build/bin/bench_solver --benchmark_repetitions=3

#include <benchmark/benchmark.h>

#include "solver/scenes.hpp"

namespace ovaldem {
namespace {

World settled_bed(double flatness) {
  AssemblySpec spec;
  spec.flatness = flatness;
  World world = make_free_fall(WorldParams{}, spec);
  settle(world, 1e-9, 300000);
  return world;
}

// Beds are settled once per flatness and kept (settling takes seconds).
World& bed(double flatness) {
  static World disks = settled_bed(1.0);
  static World ovals = settled_bed(0.5);
  return flatness == 1.0 ? disks : ovals;
}

// The ratio of the ovals' time per step to the disks' is the paper's
// "four times" figure (section 2).
void BM_SettledBed(benchmark::State& state, double flatness) {
  World& world = bed(flatness);
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations() * static_cast<long>(world.particles().size()));
  state.counters["contacts_per_element"] = 2.0 * world.contact_count() / 1000.0;
  state.counters["candidate_pairs"] = static_cast<double>(world.neighbors().pairs().size());
}
BENCHMARK_CAPTURE(BM_SettledBed, disks, 1.0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_SettledBed, ovals, 0.5)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_FreeFall(benchmark::State& state, double flatness) {
  const long steps = state.range(0);
  AssemblySpec spec;
  spec.flatness = flatness;
  for (auto _ : state) {
    state.PauseTiming();
    World world = make_free_fall(WorldParams{}, spec);
    state.ResumeTiming();
    world.run(steps);
    benchmark::DoNotOptimize(world.particles().y.data());
  }
  state.SetItemsProcessed(state.iterations() * steps * 1000);
}
BENCHMARK_CAPTURE(BM_FreeFall, disks, 1.0)->Arg(200000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreeFall, ovals, 0.5)->Arg(200000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ovaldem

BENCHMARK_MAIN();
