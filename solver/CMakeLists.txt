# The DEM library: depends on Eigen only (DESIGN.md). Never GL, PNG or FFmpeg.
add_library(ovaldem_solver
  particles.cpp
  contact_law.cpp
  neighbor_list.cpp
  world.cpp
  stability.cpp
  scenes.cpp
  measures.cpp
  specimen.cpp
  shear_test.cpp
  state_io.cpp
  snapshot.cpp
  snapshot_sink.cpp
  shear_zone.cpp
)
target_include_directories(ovaldem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ovaldem_solver PUBLIC Eigen3::Eigen)
target_compile_definitions(ovaldem_solver PUBLIC OVALDEM_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(ovaldem_solver PUBLIC Threads::Threads)
