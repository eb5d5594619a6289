find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)

# The demo's case is compiled in from apps/cases/monotonic-oval.toml.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml OVALDEM_BUILTIN_CASE)
configure_file(builtin_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/builtin_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml)
# The paper's six cases, compiled in for `ovaldem paper`.
set(OVALDEM_PAPER_CASES "")
foreach(name monotonic-circle monotonic-oval cyclic-dense-circle cyclic-dense-oval cyclic-loose-circle cyclic-loose-oval)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/${name}.toml text)
  string(APPEND OVALDEM_PAPER_CASES "    {\"${name}\", R\"ovaldem_case(${text})ovaldem_case\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/${name}.toml)
endforeach()
configure_file(paper_cases.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/paper_cases.hpp @ONLY)

# The viewer's page is compiled in from apps/view/page.html.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html OVALDEM_VIEW_PAGE)
configure_file(view_page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/view_page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# Case files are parsed in their own library so the tests can use them.
add_library(ovaldem_cases case_file.cpp)
target_include_directories(ovaldem_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ovaldem_cases PUBLIC ovaldem_solver tomlplusplus::tomlplusplus)

# The subcommands, in a library so that the tests can drive them (the
# viewer's HTTP tests serve from inside the test process).
add_library(ovaldem_commands
  demo.cpp
  interrupt.cpp
  interval.cpp
  json.cpp
  run_directory.cpp
  shear_run.cpp
  study_file.cpp
  sweep_points.cpp
  sweep_command.cpp
  render_command.cpp
  movie_command.cpp
  band_command.cpp
  export_command.cpp
  export/fields.cpp
  export/formats.cpp
  export/vtk_writer.cpp
  export/lammps_dump.cpp
  export/csv_tables.cpp
  export/export_sink.cpp
  plot_command.cpp
  series_csv.cpp
  paper_command.cpp
  view_command.cpp
  view/frame_source.cpp
  view/frame_request.cpp
  view/render_worker.cpp
  view/movie_job.cpp
  view/view_server.cpp
)
target_include_directories(ovaldem_commands PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ovaldem_commands PUBLIC ovaldem_cases ovaldem_render PRIVATE PkgConfig::HTTPLIB)

add_executable(ovaldem main.cpp)
target_link_libraries(ovaldem PRIVATE ovaldem_commands CLI11::CLI11)
