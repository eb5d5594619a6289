# Unit tests: one GoogleTest executable per module, each against analytic
# values or an independent reference (README "Tests").
# One executable per concept; ctest sees each GoogleTest case separately.
function(ovaldem_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ovaldem_solver GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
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
ovaldem_test(test_threads)
ovaldem_test(test_contact_network)
ovaldem_test(test_state_file)
target_compile_definitions(test_state_file PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(test_interval test_interval.cpp)
target_link_libraries(test_interval PRIVATE ovaldem_run GTest::gtest_main)
target_compile_definitions(test_interval PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_interval DISCOVERY_TIMEOUT 60)

add_executable(test_summary test_summary.cpp)
target_link_libraries(test_summary PRIVATE ovaldem_run GTest::gtest_main)
target_compile_definitions(test_summary PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_summary DISCOVERY_TIMEOUT 60)

foreach(name test_study_file test_run_directory test_sweep_points)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ovaldem_run GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

add_executable(test_export_fields test_export_fields.cpp)
target_link_libraries(test_export_fields PRIVATE ovaldem_export GTest::gtest_main)
gtest_discover_tests(test_export_fields DISCOVERY_TIMEOUT 60)

add_executable(test_case_file test_case_file.cpp)
target_link_libraries(test_case_file PRIVATE ovaldem_run GTest::gtest_main)
target_compile_definitions(test_case_file PRIVATE OVALDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_case_file DISCOVERY_TIMEOUT 60)

add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE ovaldem_render GTest::gtest_main)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)

add_executable(test_video test_video.cpp)
target_link_libraries(test_video PRIVATE ovaldem_render GTest::gtest_main)
gtest_discover_tests(test_video DISCOVERY_TIMEOUT 60)

add_executable(test_shear_zone test_shear_zone.cpp)
target_link_libraries(test_shear_zone PRIVATE ovaldem_render GTest::gtest_main)
gtest_discover_tests(test_shear_zone DISCOVERY_TIMEOUT 60)

add_executable(test_active_band test_active_band.cpp)
target_link_libraries(test_active_band PRIVATE ovaldem_render GTest::gtest_main)
gtest_discover_tests(test_active_band DISCOVERY_TIMEOUT 60)

add_executable(test_plot test_plot.cpp)
target_link_libraries(test_plot PRIVATE ovaldem_run GTest::gtest_main)
gtest_discover_tests(test_plot DISCOVERY_TIMEOUT 60)

add_executable(test_paper_outputs test_paper_outputs.cpp)
target_link_libraries(test_paper_outputs PRIVATE ovaldem_render nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_paper_outputs PRIVATE OVALDEM_PAPER_OUT="${OVALDEM_TESTS_OUT}/paper-quick")
gtest_discover_tests(test_paper_outputs DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED paper_quick)

# The viewer over HTTP, served inside the test process (view_fixture.hpp),
# by concern.
foreach(concern frames requests load runs)
  add_executable(test_view_${concern} test_view_${concern}.cpp)
  target_link_libraries(test_view_${concern} PRIVATE ovaldem_cli PkgConfig::HTTPLIB GTest::gtest_main)
  target_compile_definitions(test_view_${concern} PRIVATE OVALDEM_TINY_STATES="${OVALDEM_TESTS_OUT}/tiny-shear/states"
                                                          OVALDEM_TINY_CASE="${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml")
  gtest_discover_tests(test_view_${concern} DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 300)
endforeach()
