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
# apps/view/study_page.html (a study), with the stylesheet both link (apps/view/page.css).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html OVALDEM_VIEW_PAGE)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/study_page.html OVALDEM_STUDY_PAGE)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/view/page.css OVALDEM_PAGE_STYLE)
configure_file(view/page.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/view/page.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/page.html
                                                               ${CMAKE_CURRENT_SOURCE_DIR}/view/study_page.html
                                                               ${CMAKE_CURRENT_SOURCE_DIR}/view/page.css)

# The viewer: an HTTP server over the run library, rendering on this machine.
add_library(ovaldem_view
  view/frame_source.cpp
  view/frame_request.cpp
  view/render_worker.cpp
  view/movie_job.cpp
  view/guarded_server.cpp
  view/access.cpp
  view/study_view.cpp
  view/view_server.cpp
)
target_include_directories(ovaldem_view PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ovaldem_view PUBLIC ovaldem_run PRIVATE PkgConfig::HTTPLIB)

# The commands' option tables (CLI11), shared by the two faces that parse
# them: the command line and the Python module.
add_library(ovaldem_options options/common_options.cpp options/option_tables.cpp)
target_include_directories(ovaldem_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ovaldem_options PUBLIC ovaldem_run CLI11::CLI11)
target_precompile_headers(ovaldem_options PRIVATE <CLI/CLI.hpp>)

# The commands, in a library so that the tests can drive them.
add_library(ovaldem_cli
  cli/command_table.cpp
  cli/reference_command.cpp
  cli/completion_command.cpp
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
target_link_libraries(ovaldem_cli PUBLIC ovaldem_options ovaldem_view)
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

# The Python package (pybind11 from Debian): `import ovaldem`, its Python
# half apps/python/ovaldem over the extension ovaldem._ovaldem
# (apps/python/*.cpp). Built into build/python/ovaldem (the tests put
# build/python on PYTHONPATH), installed by `cmake --install` into the
# prefix's site directory, and by `pip install .` (pyproject.toml, setup.py).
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
  set(package ${CMAKE_BINARY_DIR}/python/ovaldem)
  pybind11_add_module(ovaldem_python NO_EXTRAS python/module.cpp python/state_binding.cpp python/figure_binding.cpp
                      python/case_binding.cpp python/run_binding.cpp)  # no LTO: its serial link warns
  set_target_properties(ovaldem_python PROPERTIES OUTPUT_NAME _ovaldem LIBRARY_OUTPUT_DIRECTORY ${package})
  target_link_libraries(ovaldem_python PRIVATE ovaldem_options)
  set(package_files __init__.py _ovaldem.pyi py.typed)
  foreach(file IN LISTS package_files)
    configure_file(python/ovaldem/${file} ${package}/${file} COPYONLY)
  endforeach()
  # The site directory under the prefix as the Python names it for
  # /usr/local (Debian: lib/python3.11/dist-packages, on its sys.path).
  execute_process(
    COMMAND ${OVALDEM_PYTHON} -c "import sysconfig, pathlib; p = pathlib.PurePosixPath(sysconfig.get_path('platlib', \
vars={'platbase': '/P', 'base': '/P'})); print(p.relative_to('/P/local' if str(p).startswith('/P/local/') else '/P'))"
    OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(OVALDEM_PYTHON_SITE ${site} CACHE STRING "where cmake --install puts the Python package, under the prefix")
  install(TARGETS ovaldem_python LIBRARY DESTINATION ${OVALDEM_PYTHON_SITE}/ovaldem)
  list(TRANSFORM package_files PREPEND python/ovaldem/)
  install(FILES ${package_files} DESTINATION ${OVALDEM_PYTHON_SITE}/ovaldem)
else()
  message(STATUS "Python module: not built (pybind11-dev not found)")
endif()
