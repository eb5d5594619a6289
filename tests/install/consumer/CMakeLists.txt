# SPDX-License-Identifier: MIT
# A project outside ovaldem's tree that finds an installed ovaldem and
# prepares and shears a case through its libraries (tests/install).
cmake_minimum_required(VERSION 3.20)
project(ovaldem_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ovaldem 0.1 REQUIRED)
add_executable(shear_case shear_case.cpp)
# The solver steps it; the run library only reads the case file.
target_link_libraries(shear_case PRIVATE ovaldem::solver ovaldem::run)
# With OVALDEM_ALL_HEADERS (a file that includes every installed header),
# that file too: the installed headers need none that were left out.
if(OVALDEM_ALL_HEADERS)
  add_library(all_headers OBJECT ${OVALDEM_ALL_HEADERS})
  target_link_libraries(all_headers PRIVATE ovaldem::solver ovaldem::analysis ovaldem::render ovaldem::export ovaldem::run)
endif()
