// SPDX-License-Identifier: MIT
// Solver throughput in particle-steps per second (items_per_second), on the
// paper's workload: elements of d 2.4-3.6 mm, Table 1, as disks and as the
// paper's ovals (flatness 0.5), on 1 and 2 threads.
//   SettledBed : 1000 elements stepping a bed at rest under gravity
//                (disks_rolling: the disks' with a rolling resistance)
//   PairBlocks : the pair blocks alone (centre offsets, narrow phase,
//                contact law) on that bed's pairs, frozen; per pair
//   Deposition : the LAMMPS peer's deposition stage (tests/peers/lammps
//                in.deposit: 1000 elements, 200,000 steps from the lattice)
//   Shear      : the LAMMPS peer's shear stage (in.shear): 1000 elements
//                compressed to 50 kPa, constant-volume shear at 1 /s
//   Scale      : free-fall beds of 10^3 to 10^6 elements at the paper's
//                number of elements per cell width (the cell 8 cm wide per
//                1000), 3000 steps (300 at 10^6); also bytes held per
//                element, the wall time of each phase of the step and the
//                bytes each streams per element (step_traffic.hpp)
// Not part of ctest. Run: build/bin/bench_solver --benchmark_repetitions=3
// (bench/compare_lammps.sh runs the LAMMPS peer beside it).

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "solver/pair_forces.hpp"
#include "solver/provenance.hpp"
#include "solver/scenes.hpp"
#include "solver/shear_test.hpp"
#include "solver/simd.hpp"
#include "solver/specimen.hpp"
#include "solver/step_traffic.hpp"

namespace ovaldem::solver {
namespace {

AssemblySpec assembly(double flatness) {
  AssemblySpec spec;
  spec.flatness = flatness;
  return spec;
}

// After the timing loop (state.iterations() counts the iterations done).
void report(benchmark::State& state, const World& world, long steps) {
  const auto n = static_cast<double>(world.particles().size());
  state.SetItemsProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * steps * n));
  state.counters["contacts_per_element"] = 2.0 * world.contact_count() / n;
  state.counters["candidate_pairs_per_element"] = static_cast<double>(world.neighbors().pairs().size()) / n;
  state.counters["bytes_per_element"] = static_cast<double>(world.bytes()) / n;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // of the process so far
}

// Beds are settled once per flatness and kept (settling takes seconds).
const World& bed(double flatness) {
  static std::map<double, World> beds;
  auto it = beds.find(flatness);
  if (it == beds.end()) {
    World world = make_free_fall(WorldParams{}, assembly(flatness));
    settle(world, 1e-9, 300000);
    it = beds.emplace(flatness, std::move(world)).first;
  }
  return it->second;
}

// The ratio of the ovals' time per step to the disks' is the paper's
// "four times" figure (section 2). With mu_r > 0 the disks' bed resists
// rolling (solver/rolling_law.hpp, Ai et al.'s spring) between elements
// and at the plate: what its pass costs against the disks' and the ovals'
// steps (issue 51: is a rolling resistance a cheaper stand-in for shape?).
void BM_SettledBed(benchmark::State& state, double flatness, double mu_r) {
  World world = bed(flatness);
  if (mu_r > 0.0) {
    ContactParams contact = world.params().contact, wall = world.params().wall;
    contact.rolling = wall.rolling = {mu_r, 2.25 * contact.kn * mu_r * mu_r, 0.0};
    world.set_contact(contact);
    world.set_wall(wall);
  }
  world.set_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) world.step();
  report(state, world, 1);
}
void settled_bed_runs(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->MinTime(2.0)->UseRealTime();
}
BENCHMARK_CAPTURE(BM_SettledBed, disks, 1.0, 0.0)->Apply(settled_bed_runs);
BENCHMARK_CAPTURE(BM_SettledBed, disks_rolling, 1.0, 0.2)->Apply(settled_bed_runs);
BENCHMARK_CAPTURE(BM_SettledBed, ovals, 0.5, 0.0)->Apply(settled_bed_runs);

// The same input at every iteration: the pairs' state converges to a fixed
// point of the tracked contacts after the first, so the figure is the
// kernels' own cost per pair, and kernel changes show through the drift of
// a shared host better than in BM_SettledBed, whose bed moves on.
void BM_PairBlocks(benchmark::State& state, double flatness) {
  const World& world = bed(flatness);
  const Particles& p = world.particles();
  ContactPairs pairs = world.neighbors().pairs();
  PairForces forces;
  forces.resize(pairs.size());
  const ContactLaw law(world.params().contact);
  PairScratch scratch;
  const WorldParams& params = world.params();
  const PairForceJob job{p,          pairs, forces, law, params.dt, params.width, params.max_overlap_ratio,
                         p.shapes(), false, false};
  for (auto _ : state) {
    for (std::size_t begin = 0; begin < pairs.size(); begin += kPairBlock) {
      PairBlockResult result;
      pair_forces_block(job, begin, std::min(begin + kPairBlock, pairs.size()), scratch, result);
      benchmark::DoNotOptimize(result);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pairs.size()));
  state.counters["ns_per_pair"] = benchmark::Counter(static_cast<double>(state.iterations() * pairs.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["touching_fraction"] =
      static_cast<double>(std::count(pairs.touching.begin(), pairs.touching.end(), 1)) /
      static_cast<double>(pairs.size());
}
BENCHMARK_CAPTURE(BM_PairBlocks, disks, 1.0)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();
BENCHMARK_CAPTURE(BM_PairBlocks, ovals, 0.5)->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();

void BM_Deposition(benchmark::State& state, double flatness) {
  constexpr long kSteps = 200000;  // in.deposit's nsteps
  std::optional<World> world;
  for (auto _ : state) {
    state.PauseTiming();
    world.emplace(make_free_fall(WorldParams{}, assembly(flatness)));
    world->set_threads(static_cast<int>(state.range(0)));
    state.ResumeTiming();
    world->run(kSteps);
  }
  report(state, *world, kSteps);
}
BENCHMARK_CAPTURE(BM_Deposition, disks, 1.0)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Deposition, ovals, 0.5)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// A specimen like the peer's (in.compress): deposited with the material's
// friction, compressed to 50 kPa. Prepared once per flatness.
const World& specimen(double flatness) {
  static std::map<double, World> specimens;
  auto it = specimens.find(flatness);
  if (it == specimens.end()) {
    PreparationParams p;
    p.assembly = assembly(flatness);
    p.sigma_v0 = 50e3;
    p.max_time = 4.0;
    it = specimens.emplace(flatness, prepare_specimen(WorldParams{}, p, {}, 2).world).first;
  }
  return it->second;
}

void BM_Shear(benchmark::State& state, double flatness) {
  constexpr long kSteps = 100000;
  std::optional<World> world;
  for (auto _ : state) {
    state.PauseTiming();
    world.emplace(specimen(flatness));
    world->set_threads(static_cast<int>(state.range(0)));
    ShearParams p;
    p.strain_rate = 1.0;  // in.shear: 0.1 m/s over ~0.1 m
    ShearTest test(*world, p);
    state.ResumeTiming();
    for (long s = 0; s < kSteps; ++s) test.step(s % 500 == 0);  // sampled like a run
  }
  report(state, *world, kSteps);
}
BENCHMARK_CAPTURE(BM_Shear, disks, 1.0)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Shear, ovals, 0.5)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The paper's free fall of 1000 elements after 40,000 steps (the lower
// layers have landed, the upper still fall), laid side by side `copies`
// times in a cell as many times wider: every size has the same state per
// column, so the cost per element can only change through memory.
World tiled_free_fall(double flatness, int copies) {
  static std::map<double, World> columns;
  auto it = columns.find(flatness);
  if (it == columns.end()) {
    World world = make_free_fall(WorldParams{}, assembly(flatness));
    world.set_threads(2);
    world.run(40000);
    it = columns.emplace(flatness, std::move(world)).first;
  }
  const World& column = it->second;
  const Particles& q = column.particles();
  WorldParams params = column.params();
  const double width = params.width;
  params.width = width * copies;
  Particles p;
  for (int c = 0; c < copies; ++c)
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double x = q.x[i] - width * std::floor(q.x[i] / width) + c * width;
      const std::size_t k =
          p.add(x, q.y[i], q.theta[i], q.semi_major[i], q.semi_minor[i], params.density, params.thickness);
      p.vx[k] = q.vx[i];
      p.vy[k] = q.vy[i];
      p.omega[k] = q.omega[i];
    }
  World world(params, std::move(p));
  world.bottom() = column.bottom();
  world.bottom().spring.assign(world.particles().size(), 0.0);
  world.bottom().touching.assign(world.particles().size(), 0);
  return world;
}

// Per particle-step: particle-steps per second, the wall time of each phase
// [ns] and the bytes each streams (step_traffic.hpp's model).
void BM_Scale(benchmark::State& state, double flatness) {
  const auto elements = state.range(0);
  const long steps = elements >= 1000000 ? 300 : 3000;
  World world = tiled_free_fall(flatness, static_cast<int>(elements / 1000));
  world.set_threads(static_cast<int>(state.range(1)));
  world.run(500);  // the contacts' history builds up again, the elements sorted in space
  const long rebuilds = world.neighbors().rebuild_count();
  world.time_phases(true);
  for (auto _ : state) world.run(steps);
  report(state, world, steps);
  const double particle_steps = static_cast<double>(state.iterations() * steps) * static_cast<double>(elements);
  const double steps_per_rebuild = static_cast<double>(state.iterations() * steps) /
                                   static_cast<double>(world.neighbors().rebuild_count() - rebuilds);
  const World::PhaseTimes times = world.phase_times();
  state.counters["steps_per_rebuild"] = steps_per_rebuild;
  state.counters["particle_steps_per_s"] = particle_steps / (times.rebuild + times.pairs + times.elements);
  state.counters["ns_rebuild"] = 1e9 * times.rebuild / particle_steps;
  state.counters["ns_pairs"] = 1e9 * times.pairs / particle_steps;
  state.counters["ns_elements"] = 1e9 * times.elements / particle_steps;
  const StepTraffic traffic = step_traffic(world, steps_per_rebuild);
  state.counters["B_rebuild"] = traffic.rebuild.total();
  state.counters["B_pairs"] = traffic.pairs.total();
  state.counters["B_elements"] = traffic.elements.total();
  state.counters["B_streamed"] = traffic.total();
}
BENCHMARK_CAPTURE(BM_Scale, disks, 1.0)
    ->ArgNames({"elements", "threads"})
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scale, ovals, 0.5)
    ->ArgNames({"elements", "threads"})
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ovaldem::solver

namespace {

// The value of the first line of `path` that starts with `key` ("" none).
std::string first_line(const char* path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return line.substr(line.find(':') + 2);
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // What a quoted ratio was measured on and with (docs/PERFORMANCE.md).
  benchmark::AddCustomContext("ovaldem", ovaldem::solver::software_name());
  benchmark::AddCustomContext("cpu", first_line("/proc/cpuinfo", "model name"));
  benchmark::AddCustomContext("l2_per_core_KiB", std::to_string(sysconf(_SC_LEVEL2_CACHE_SIZE) / 1024));
  benchmark::AddCustomContext("simd", ovaldem::solver::simd::name(ovaldem::solver::simd::level()));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
