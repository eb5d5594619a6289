# SPDX-License-Identifier: MIT
# The tests, a folder per kind, each with its own CMake file: unit/ (GoogleTest,
# a module each), cli/ (the command line end to end, studies, Slurm),
# browser/ (the viewer in chromium), python/ (the module under pytest), docs/ (the manual's build), fuzz/ (the readers' fuzz targets and
# their replay), bench/ (benchmarks, not in ctest). Shared inputs: cases/,
# studies/, data/, peers/; every test works under build/tests.
find_package(GTest REQUIRED)
include(GoogleTest)
set(OVALDEM_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(OVALDEM_TESTS_OUT ${CMAKE_CURRENT_BINARY_DIR})

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(browser)
add_subdirectory(python)
add_subdirectory(fuzz)
add_subdirectory(install)
add_subdirectory(peers/lammps)
add_subdirectory(docs)
if(OVALDEM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
