# The Python module (apps/python) under pytest, against the command line:
# where the module is built (not in the sanitizer and fuzz builds, whose
# instrumented objects python3 cannot load).
if(TARGET ovaldem_python)
  add_test(NAME python.module
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:ovaldem_python> OVALDEM=$<TARGET_FILE:ovaldem>
                   TINY_CASE=${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml
                   ${OVALDEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${OVALDEM_TESTS_OUT})
  set_tests_properties(python.module PROPERTIES TIMEOUT 600)
endif()
