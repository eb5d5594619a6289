# SPDX-License-Identifier: MIT
# cmake --install and find_package(ovaldem): the build installed to a
# temporary prefix, and a project outside the tree built against it. Not in
# the sanitizer and fuzz builds: their libraries need the sanitizers'
# runtime, which the installed targets do not carry to a consumer.
if(NOT OVALDEM_SANITIZE AND NOT OVALDEM_FUZZ)
  add_test(NAME install.find_package_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/installed)
  set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
endif()
