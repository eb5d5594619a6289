# SPDX-License-Identifier: MIT
# Fuzz targets of the readers (issue 18). With OVALDEM_FUZZ (clang) each is a
# libFuzzer binary (bash build.sh fuzz [SECONDS] runs them); in every other
# build each is linked with replay_main.cpp and ctest feeds it its seed
# corpus (seeds.txt) and every input a fuzzer once found (regressions/TARGET),
# so those stay fixed, under the sanitizers too.
file(STRINGS seeds.txt lines REGEX "^fuzz_")
foreach(line ${lines})
  string(REPLACE " " ";" words "${line}")
  list(POP_FRONT words target)
  if(OVALDEM_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp replay_main.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  # Each links the layer its reader lies in, no more: the fuzz build
  # compiles (with clang, under ASan) only what the readers use.
  if(target STREQUAL "fuzz_frame_request")
    target_link_libraries(${target} PRIVATE ovaldem_view PkgConfig::HTTPLIB)
  elseif(target STREQUAL "fuzz_state")
    target_link_libraries(${target} PRIVATE ovaldem_solver)
  else()
    target_link_libraries(${target} PRIVATE ovaldem_run)
  endif()
  set(inputs "")
  foreach(dir ${words})
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/${dir})
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  # A libFuzzer binary, too, runs the files it is given once. From the
  # repository: the seed studies name their base cases relative to it.
  add_test(NAME fuzz.${target}_replays_its_inputs COMMAND ${target} ${inputs} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz.${target}_replays_its_inputs PROPERTIES TIMEOUT 120)
endforeach()
