# SPDX-License-Identifier: MIT
# Unit tests: a GoogleTest executable per layer (test_solver, test_export,
# test_render, test_run, test_view), a file per module, each against analytic
# values or an independent reference (docs/CONTRIBUTING.md "Tests"); ctest sees
# each GoogleTest case separately, and `test_LAYER --gtest_filter=Suite.*` runs
# one module's. An executable per layer, not per module, and a precompiled
# header per executable: compiling GoogleTest's and the layer's headers once
# instead of in each file is what kept CI inside its time (issue 50).
# OVALDEM_SOURCE_DIR finds the shared inputs (tests/cases, tests/data).
# HELPERS: the cases a test runs as a child process of its own executable
# (a gtest filter), not tests by themselves: ctest leaves them out.
set(src ${PROJECT_SOURCE_DIR})
function(ovaldem_unit_tests name)
  cmake_parse_arguments(arg "" "LIBRARY;HELPERS" "SOURCES;HEADERS;PROPERTIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARY} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <cmath> <filesystem> <fstream> <string> <vector>
                                            ${arg_HEADERS})
  set(discover DISCOVERY_TIMEOUT 60)
  if(arg_HELPERS)
    list(APPEND discover TEST_FILTER -${arg_HELPERS})
  endif()
  if(arg_PROPERTIES)
    list(APPEND discover PROPERTIES ${arg_PROPERTIES})
  endif()
  gtest_discover_tests(${name} ${discover})
endfunction()

ovaldem_unit_tests(test_solver LIBRARY ovaldem_solver HELPERS Simd.PrintOutcome
  HEADERS ${src}/solver/world.hpp ${src}/solver/shear_test.hpp ${src}/solver/specimen.hpp
  SOURCES test_contact_law.cpp test_rolling_law.cpp test_rolling_world.cpp test_plate_contact.cpp test_periodic.cpp test_energy.cpp
          test_determinism.cpp test_validation.cpp test_ellipse_contact.cpp test_contact_depth.cpp test_guards.cpp test_oval_dynamics.cpp
          test_shear.cpp test_stress_control.cpp test_density_target.cpp test_threads.cpp test_contact_network.cpp
          test_world_evaluate.cpp test_state_file.cpp test_neighbor_list.cpp test_pair_blocks.cpp test_free_fall_cloud.cpp)
ovaldem_unit_tests(test_export LIBRARY ovaldem_export SOURCES test_export_fields.cpp)
ovaldem_unit_tests(test_render LIBRARY ovaldem_render HELPERS VideoChild.*
  HEADERS ${src}/render/figure.hpp ${src}/render/gl_context.hpp ${src}/render/video_encoder.hpp
  SOURCES test_render.cpp test_video.cpp test_shear_zone.cpp test_active_band.cpp)
ovaldem_unit_tests(test_run LIBRARY ovaldem_run
  HEADERS <nlohmann/json.hpp> ${src}/run/case_file.hpp ${src}/run/study_file.hpp ${src}/run/series_csv.hpp
  SOURCES test_case_file.cpp test_study_file.cpp test_run_directory.cpp test_sweep_points.cpp test_summary.cpp
          test_reference.cpp test_interval.cpp test_sweep_plot.cpp test_plot.cpp)

# The viewer over HTTP, served inside the test process (view_fixture.hpp),
# a file per concern.
ovaldem_unit_tests(test_view LIBRARY ovaldem_view HEADERS "view_fixture.hpp"
  SOURCES test_view_frames.cpp test_view_requests.cpp test_view_load.cpp test_view_runs.cpp test_view_study.cpp
  PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 300)
target_link_libraries(test_view PRIVATE PkgConfig::HTTPLIB)
target_compile_definitions(test_view PRIVATE OVALDEM_TINY_STATES="${OVALDEM_TESTS_OUT}/tiny-shear/states"
                                             OVALDEM_TINY_CASE="${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml"
                                             OVALDEM_TINY_STUDY="${OVALDEM_TESTS_DIR}/studies/tiny.toml")

# The files `ovaldem paper --quick` wrote (the paper_quick fixture).
add_executable(test_paper_outputs test_paper_outputs.cpp)
target_link_libraries(test_paper_outputs PRIVATE ovaldem_render nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_paper_outputs PRIVATE OVALDEM_PAPER_OUT="${OVALDEM_TESTS_OUT}/paper-quick")
gtest_discover_tests(test_paper_outputs DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED paper_quick)
