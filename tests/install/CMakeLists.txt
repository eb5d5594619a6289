# SPDX-License-Identifier: MIT
# cmake --install and find_package(ovaldem): the build installed to a
# temporary prefix, and a project outside the tree built against it. Not in
# the sanitizer and fuzz builds: their libraries need the sanitizers'
# runtime, which the installed targets do not carry to a consumer.
# With the Python package built, it too is installed and imported from the prefix.
if(NOT OVALDEM_SANITIZE AND NOT OVALDEM_FUZZ)
  set(python_args "")
  if(TARGET ovaldem_python)
    set(python_args ${OVALDEM_PYTHON} ${OVALDEM_PYTHON_SITE})
  endif()
  add_test(NAME install.find_package_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/installed ${python_args})
  set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
endif()
