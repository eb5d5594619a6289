# The faces: the command line (apps/cli, a file per command) and the
# browser viewer (apps/view), over the run library.
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The demo's case is compiled in from apps/cases/monotonic-oval.toml.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml OVALDEM_BUILTIN_CASE)
configure_file(cli/builtin_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/cli/builtin_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml)
# The viewer's page is compiled in from apps/view/page.html.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html OVALDEM_VIEW_PAGE)
configure_file(view/page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/view/page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html)

# The viewer: an HTTP server over the run library, rendering on this machine.
add_library(ovaldem_view
  view/frame_source.cpp
  view/frame_request.cpp
  view/render_worker.cpp
  view/movie_job.cpp
  view/view_server.cpp
)
target_include_directories(ovaldem_view PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ovaldem_view PUBLIC ovaldem_run PRIVATE PkgConfig::HTTPLIB)

# The commands, in a library so that the tests can drive them.
add_library(ovaldem_cli
  cli/command_table.cpp
  cli/options.cpp
  cli/demo.cpp
  cli/prepare_command.cpp
  cli/shear_command.cpp
  cli/run_command.cpp
  cli/render_command.cpp
  cli/movie_command.cpp
  cli/export_command.cpp
  cli/band_command.cpp
  cli/plot_command.cpp
  cli/paper_command.cpp
  cli/sweep_command.cpp
  cli/view_command.cpp
)
target_include_directories(ovaldem_cli PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ovaldem_cli PUBLIC ovaldem_run ovaldem_view CLI11::CLI11)

add_executable(ovaldem main.cpp)
target_link_libraries(ovaldem PRIVATE ovaldem_cli)
