# SPDX-License-Identifier: MIT
# The LAMMPS peer: the rolling resistance stepped by ovaldem and by Debian's
# LAMMPS side by side (rolling_peer.cpp). The performance peer beside it
# runs by hand (run.sh, README.md).
add_executable(rolling_peer rolling_peer.cpp)
target_link_libraries(rolling_peer PRIVATE ovaldem_solver)
find_program(OVALDEM_LMP lmp)
if(OVALDEM_LMP)
  add_test(NAME peer.lammps_rolling COMMAND rolling_peer ${OVALDEM_LMP} ${OVALDEM_TESTS_OUT}/lammps-rolling)
  set_tests_properties(peer.lammps_rolling PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "agree within 0.5%")
endif()
