# SPDX-License-Identifier: MIT
# The DEM library: depends on Eigen only. Never GL, PNG or FFmpeg.
ovaldem_library(ovaldem_solver
  particles.cpp
  contact_law.cpp
  rolling_law.cpp
  neighbor_list.cpp
  pair_results.cpp
  pair_forces.cpp
  pair_sums.cpp
  spatial_order.cpp
  thread_pool.cpp
  leapfrog.cpp
  simd.cpp
  step_schedule.cpp
  world.cpp
  plate.cpp
  step_traffic.cpp
  stability.cpp
  scenes.cpp
  measures.cpp
  specimen.cpp
  shear_test.cpp
  crc32.cpp
  output_file.cpp
  state_io.cpp
  contact_network.cpp
  snapshot.cpp
  snapshot_sink.cpp
  provenance.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/provenance_values.cpp
)
# The commit a build is made from, read at every build (not at configure
# time, which would go stale with the next commit). OVALDEM_COMMIT stands in
# for git where there is none (a source tarball).
set(OVALDEM_COMMIT "" CACHE STRING "The commit to record where the source is not a git checkout")
add_custom_target(ovaldem_provenance
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/provenance_values.cpp
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCOMMIT=${OVALDEM_COMMIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/provenance.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/provenance_values.cpp
  COMMENT "Reading the build's commit")
add_dependencies(ovaldem_solver ovaldem_provenance)
target_link_libraries(ovaldem_solver PUBLIC Eigen3::Eigen)
target_compile_definitions(ovaldem_solver PUBLIC OVALDEM_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(ovaldem_solver PUBLIC Threads::Threads)
# The step's batched passes vectorise under `#pragma omp simd` (no OpenMP
# runtime: -fopenmp-simd only honours the pragma). For that, square roots
# need not set errno and floating-point operations are taken not to trap
# (nothing here reads errno or the FP environment): both let the compiler
# evaluate the arms of a select unconditionally; neither changes a result
# (no reassociation, no contraction).
target_compile_options(ovaldem_solver PRIVATE -fopenmp-simd -fno-math-errno -fno-trapping-math)
