# SPDX-License-Identifier: MIT
# The viewer end to end in a real headless browser (tests/browser): needs
# node, Debian's chromium and playwright-core (`bash build.sh test` installs
# them). AUTO runs it where they are; ON insists.
set(OVALDEM_BROWSER_TEST AUTO CACHE STRING "Browser test of ovaldem view: AUTO, ON or OFF")
find_program(OVALDEM_NODE node)
set(browser_dir ${CMAKE_CURRENT_SOURCE_DIR})
if(OVALDEM_NODE AND EXISTS /usr/bin/chromium AND EXISTS ${browser_dir}/node_modules/playwright-core)
  set(have_browser TRUE)
else()
  set(have_browser FALSE)
endif()
if(OVALDEM_BROWSER_TEST STREQUAL "ON" AND NOT have_browser)
  message(FATAL_ERROR "OVALDEM_BROWSER_TEST=ON needs node, /usr/bin/chromium and "
                      "tests/browser/node_modules (bash build.sh test installs them)")
endif()
if(have_browser AND NOT OVALDEM_BROWSER_TEST STREQUAL "OFF")
  add_test(NAME browser.view
           COMMAND ${OVALDEM_NODE} view.test.mjs $<TARGET_FILE:ovaldem> ${OVALDEM_TESTS_OUT}/tiny-shear/states
                   ${OVALDEM_TESTS_DIR}/cases/tiny-shear.toml ${OVALDEM_TESTS_OUT}/browser-view
           WORKING_DIRECTORY ${browser_dir})
  # Alone: on a loaded 2-core machine chromium's layout and the frames'
  # arrival raced (a frame compared while its resized successor was on the way).
  set_tests_properties(browser.view PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 300 RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "all checks passed" FAIL_REGULAR_EXPRESSION "FAIL")
  # Beyond loopback: the printed address with its token, then the cookie alone.
  add_test(NAME browser.view_token
           COMMAND ${OVALDEM_NODE} view_token.test.mjs $<TARGET_FILE:ovaldem> ${OVALDEM_TESTS_OUT}/tiny-shear/states
           WORKING_DIRECTORY ${browser_dir})
  set_tests_properties(browser.view_token PROPERTIES FIXTURES_REQUIRED tiny_shear TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "all checks passed" FAIL_REGULAR_EXPRESSION "FAIL")
  # A study: run from the page, a failure and its retry, a point's frame, two side by side.
  add_test(NAME browser.view_study
           COMMAND ${OVALDEM_NODE} study.test.mjs $<TARGET_FILE:ovaldem> ${OVALDEM_TESTS_DIR}/studies/tiny.toml
                   ${OVALDEM_TESTS_OUT}/browser-study
           WORKING_DIRECTORY ${browser_dir})
  # Alone, as browser.view: four runs at a time beside chromium.
  set_tests_properties(browser.view_study PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "all checks passed" FAIL_REGULAR_EXPRESSION "FAIL")
else()
  message(STATUS "browser test of ovaldem view: not run (OVALDEM_BROWSER_TEST=${OVALDEM_BROWSER_TEST}, "
                 "node, chromium and playwright-core found: ${have_browser})")
endif()
