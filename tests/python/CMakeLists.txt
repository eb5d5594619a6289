# SPDX-License-Identifier: MIT
# The Python module (apps/python) under pytest, against the command line:
# where the module is built (not in the sanitizer and fuzz builds, whose
# instrumented objects python3 cannot load).
# With OVALDEM_REQUIRE_TEST_DEPS (bash build.sh test, CI) the module must be
# built, and a test skipped for a missing package fails (conftest.py).
if(OVALDEM_REQUIRE_TEST_DEPS AND NOT TARGET ovaldem_python AND NOT OVALDEM_SANITIZE AND NOT OVALDEM_FUZZ)
  message(FATAL_ERROR "OVALDEM_REQUIRE_TEST_DEPS: the Python module is not built (pybind11-dev, python3-dev; "
                      "bash build.sh test installs them)")
endif()
if(TARGET ovaldem_python)
  if(OVALDEM_REQUIRE_TEST_DEPS)
    set(require_deps 1)
  else()
    set(require_deps 0)
  endif()
  add_test(NAME python.module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python OVALDEM=$<TARGET_FILE:ovaldem>
                   TINY_CASE=${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml OVALDEM_REQUIRE_TEST_DEPS=${require_deps}
                   ${OVALDEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${OVALDEM_TESTS_OUT})
  set_tests_properties(python.module PROPERTIES TIMEOUT 600)
  # mypy --strict on the package, these tests and the notebook; stubtest of the stub.
  add_test(NAME python.types COMMAND ${OVALDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/typecheck.py ${CMAKE_BINARY_DIR}/python)
  set_tests_properties(python.types PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "types: all checks passed")
  # pip install from the checkout into a venv (pyproject.toml, setup.py).
  add_test(NAME python.pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${OVALDEM_PYTHON} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   $<TARGET_FILE:ovaldem> ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/pip-install)
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "pip install: the venv imports"
                       RUN_SERIAL TRUE)  # it builds in the build folder
endif()
