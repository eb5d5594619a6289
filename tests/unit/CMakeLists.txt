# SPDX-License-Identifier: MIT
# Unit tests: one GoogleTest executable per module, each against analytic
# values or an independent reference (docs/CONTRIBUTING.md "Tests"). One executable per concept, linked with the library it tests (default the
# solver's); ctest sees each GoogleTest case separately. OVALDEM_SOURCE_DIR
# finds the shared inputs (tests/cases, tests/data).
# HELPERS: the cases a test runs as a child process of its own executable
# (a gtest filter), not tests by themselves: ctest leaves them out.
function(ovaldem_test name)
  cmake_parse_arguments(arg "" "HELPERS" "" ${ARGN})
  set(library ${arg_UNPARSED_ARGUMENTS})
  if(NOT library)
    set(library ovaldem_solver)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(arg_HELPERS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER -${arg_HELPERS})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

ovaldem_test(test_contact_law)
ovaldem_test(test_plate_contact)
ovaldem_test(test_periodic)
ovaldem_test(test_energy)
ovaldem_test(test_determinism)
ovaldem_test(test_validation)
ovaldem_test(test_ellipse_contact)
ovaldem_test(test_contact_depth)
ovaldem_test(test_guards)
ovaldem_test(test_oval_dynamics)
ovaldem_test(test_shear)
ovaldem_test(test_stress_control)
ovaldem_test(test_density_target)
ovaldem_test(test_threads HELPERS Simd.PrintOutcome)
ovaldem_test(test_contact_network)
ovaldem_test(test_state_file)
ovaldem_test(test_neighbor_list)
ovaldem_test(test_pair_blocks)

ovaldem_test(test_case_file ovaldem_run)
ovaldem_test(test_study_file ovaldem_run)
ovaldem_test(test_run_directory ovaldem_run)
ovaldem_test(test_sweep_points ovaldem_run)
ovaldem_test(test_summary ovaldem_run)
ovaldem_test(test_reference ovaldem_run)
ovaldem_test(test_interval ovaldem_run)
ovaldem_test(test_sweep_plot ovaldem_run)
ovaldem_test(test_plot ovaldem_run)
ovaldem_test(test_export_fields ovaldem_export)
ovaldem_test(test_render ovaldem_render)
ovaldem_test(test_video ovaldem_render HELPERS VideoChild.*)
ovaldem_test(test_shear_zone ovaldem_render)
ovaldem_test(test_active_band ovaldem_render)

add_executable(test_paper_outputs test_paper_outputs.cpp)
target_link_libraries(test_paper_outputs PRIVATE ovaldem_render nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_paper_outputs PRIVATE OVALDEM_PAPER_OUT="${OVALDEM_TESTS_OUT}/paper-quick")
gtest_discover_tests(test_paper_outputs DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED paper_quick)

# The viewer over HTTP, served inside the test process (view_fixture.hpp),
# by concern.
foreach(concern frames requests load runs study)
  add_executable(test_view_${concern} test_view_${concern}.cpp)
  target_link_libraries(test_view_${concern} PRIVATE ovaldem_cli PkgConfig::HTTPLIB GTest::gtest_main)
  target_compile_definitions(test_view_${concern} PRIVATE OVALDEM_TINY_STATES="${OVALDEM_TESTS_OUT}/tiny-shear/states"
                                                          OVALDEM_TINY_CASE="${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml"
                                                          OVALDEM_TINY_STUDY="${OVALDEM_TESTS_DIR}/studies/tiny.toml")
  gtest_discover_tests(test_view_${concern} DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 300)
endforeach()
