# SPDX-License-Identifier: MIT
# The benchmarks (Google Benchmark; not part of ctest): bash build.sh bench,
# build/bin/bench_render, bash tests/bench/scale_series.sh (BM_Scale in
# alternating rounds, with medians and ranges) and
# bash tests/bench/bench_vs_lammps.sh beside the LAMMPS peer.
find_package(benchmark REQUIRED)
add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE ovaldem_solver benchmark::benchmark)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE ovaldem_render benchmark::benchmark)
