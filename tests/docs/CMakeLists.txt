# SPDX-License-Identifier: MIT
# The manual (docs/, Sphinx) built as `bash build.sh docs` builds it, warnings
# as errors: a broken cross-reference, include or figure fails. Its tables
# come from the built ovaldem (`ovaldem reference`), its API page from the
# built module, and its notebook runs on the golden demo's run. Where the
# module is built (not in the sanitizer and fuzz builds).
if(NOT TARGET ovaldem_python)
  return()
endif()
execute_process(COMMAND /usr/bin/python3 -c "import sphinx, myst_parser, nbsphinx, sphinx_rtd_theme, matplotlib"
                RESULT_VARIABLE sphinx_missing OUTPUT_QUIET ERROR_QUIET)
if(sphinx_missing)
  if(OVALDEM_REQUIRE_TEST_DEPS)
    message(FATAL_ERROR "OVALDEM_REQUIRE_TEST_DEPS: the manual's test needs python3-sphinx, python3-myst-parser, "
                        "python3-nbsphinx, python3-sphinx-rtd-theme, pandoc and python3-matplotlib (bash build.sh test installs them)")
  endif()
  message(STATUS "Sphinx, MyST or nbsphinx missing: the test docs.manual is left out")
  return()
endif()
add_test(NAME docs.manual
         COMMAND ${CMAKE_COMMAND} -E env OVALDEM_BIN=$<TARGET_FILE:ovaldem>
                 OVALDEM_PYTHONPATH=${CMAKE_BINARY_DIR}/python OVALDEM_RUN=${OVALDEM_TESTS_OUT}/golden-demo/run
                 /usr/bin/python3 -m sphinx -W --keep-going -q -b html -d ${CMAKE_BINARY_DIR}/docs/doctrees
                 ${PROJECT_SOURCE_DIR}/docs ${CMAKE_BINARY_DIR}/docs/html)
set_tests_properties(docs.manual PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED golden_demo)
