find_package(GTest REQUIRED)
include(GoogleTest)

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
ovaldem_test(test_oval_dynamics)

if(OVALDEM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_solver bench_solver.cpp)
  target_link_libraries(bench_solver PRIVATE ovaldem_solver benchmark::benchmark)
endif()
