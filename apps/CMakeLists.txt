# SPDX-License-Identifier: MIT
# The faces: the command line (apps/cli, a file per command) and the
# browser viewer (apps/view), over the run library.
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The demo's case is compiled in from apps/cases/monotonic-oval.toml.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml OVALDEM_BUILTIN_CASE)
configure_file(cli/builtin_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/cli/builtin_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml)
# The viewer's pages are compiled in from apps/view/page.html (a run) and
# apps/view/study_page.html (a study).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html OVALDEM_VIEW_PAGE)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/study_page.html OVALDEM_STUDY_PAGE)
configure_file(view/page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/view/page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html
                                                               ${CMAKE_CURRENT_SOURCE_DIR}/view/study_page.html)

# The viewer: an HTTP server over the run library, rendering on this machine.
add_library(ovaldem_view
  view/frame_source.cpp
  view/frame_request.cpp
  view/render_worker.cpp
  view/movie_job.cpp
  view/guarded_server.cpp
  view/study_view.cpp
  view/view_server.cpp
)
target_include_directories(ovaldem_view PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ovaldem_view PUBLIC ovaldem_run PRIVATE PkgConfig::HTTPLIB)

# The commands, in a library so that the tests can drive them.
add_library(ovaldem_cli
  cli/command_table.cpp
  cli/reference_command.cpp
  cli/completion_command.cpp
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
# CLI11 is slow to compile, and every command's file includes it: once.
target_precompile_headers(ovaldem_cli PRIVATE <CLI/CLI.hpp>)

add_executable(ovaldem main.cpp)
target_link_libraries(ovaldem PRIVATE ovaldem_cli)

# The man page from the binary's --help texts (help2man), and the bash
# completion from its option tables (`ovaldem completion`): both made from
# the binary, so neither can fall behind it.
find_program(OVALDEM_HELP2MAN help2man)
if(OVALDEM_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/ovaldem.1
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_page.sh $<TARGET_FILE:ovaldem> ${CMAKE_BINARY_DIR}/ovaldem.1
    DEPENDS ovaldem ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_page.sh
    COMMENT "Writing the man page (help2man)")
  add_custom_target(ovaldem_man ALL DEPENDS ${CMAKE_BINARY_DIR}/ovaldem.1)
else()
  message(STATUS "Man page: not made (help2man not found)")
endif()
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/ovaldem.bash-completion
  COMMAND $<TARGET_FILE:ovaldem> completion > ${CMAKE_BINARY_DIR}/ovaldem.bash-completion
  DEPENDS ovaldem
  COMMENT "Writing the bash completion")
add_custom_target(ovaldem_completion ALL DEPENDS ${CMAKE_BINARY_DIR}/ovaldem.bash-completion)

# The Python module (pybind11 from Debian): `import ovaldem` (apps/python).
# Built into build/python; build.sh puts that folder on python3's path.
# Not in the sanitizer and fuzz builds: python3 cannot load their objects.
# For Debian's python3 (its numpy and pytest are Debian packages), not
# whichever python3 comes first on PATH.
find_program(OVALDEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH DOC "the Python of the module and its tests")
if(NOT OVALDEM_SANITIZE AND NOT OVALDEM_FUZZ AND OVALDEM_PYTHON)
  set(Python_EXECUTABLE ${OVALDEM_PYTHON})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG)
endif()
if(pybind11_FOUND)
  pybind11_add_module(ovaldem_python NO_EXTRAS python/module.cpp)  # no LTO: its serial link warns
  set_target_properties(ovaldem_python PROPERTIES OUTPUT_NAME ovaldem LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  target_link_libraries(ovaldem_python PRIVATE ovaldem_cli)
else()
  message(STATUS "Python module: not built (pybind11-dev not found)")
endif()
