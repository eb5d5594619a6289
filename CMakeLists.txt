# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(ovaldem VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver is only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings on everywhere; no fused multiply-add contraction so that results do
# not depend on what the compiler chooses to fuse (determinism: identical runs give identical bytes).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# Position-independent code (for the Python module) without giving up
# inlining: a library's functions are not interposed.
add_compile_options(-fno-semantic-interposition)

# The suite under AddressSanitizer and UndefinedBehaviorSanitizer (a build
# folder of its own: bash build.sh sanitize); any report fails the test.
option(OVALDEM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(OVALDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets of the readers (clang only; a build folder of its own:
# bash build.sh fuzz). Everything is built for them with ASan and UBSan.
option(OVALDEM_FUZZ "Build the fuzz targets with libFuzzer" OFF)
if(OVALDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OVALDEM_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  # -Wno-pass-failed: at the fuzz build's -O1 clang does not vectorize the
  # solver's simd loops, and says so for each.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -Wno-pass-failed)
  add_link_options(-fsanitize=address,undefined)
endif()

# The solver alone (Eigen only: no OSMesa, FFmpeg, CLI11 or toml++), for a
# project that links ovaldem::solver and draws nothing.
option(OVALDEM_SOLVER_ONLY "Configure the solver library alone" OFF)
# Tests and benchmarks only where ovaldem is the project being built, not
# where another project adds it as a subdirectory.
option(OVALDEM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(OVALDEM_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
# Every test runs or the suite fails: no test is left out or skipped for a
# missing dependency (bash build.sh test, and so CI, turns it on).
option(OVALDEM_REQUIRE_TEST_DEPS "Fail where a test's dependency is missing instead of leaving the test out" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)

# A library of the installed layers (solver, analysis, render, export, run):
# its headers found as "LAYER/name.hpp" from the source tree, and from
# include/ovaldem once installed (install.cmake installs it).
function(ovaldem_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ovaldem>)
endfunction()

find_package(Eigen3 3.3 REQUIRED CONFIG)
add_subdirectory(solver)
add_subdirectory(analysis)
if(NOT OVALDEM_SOLVER_ONLY)
  find_package(nlohmann_json 3 REQUIRED)  # the run library's JSON, and the tests' readers
  add_subdirectory(render)
  add_subdirectory(export)
  add_subdirectory(run)
  add_subdirectory(apps)
  if(OVALDEM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

# cmake --install: bin/ovaldem, the libraries, their headers under
# include/ovaldem/, the CMake package (find_package(ovaldem)), the cases and
# studies, the man page and the bash completion.
include(install.cmake)
