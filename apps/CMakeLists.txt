find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)

# The demo's case is compiled in from apps/cases/monotonic-oval.toml.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml OVALDEM_BUILTIN_CASE)
configure_file(builtin_case.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/builtin_case.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/monotonic-oval.toml)
# The paper's six cases, compiled in for `ovaldem paper`.
set(OVALDEM_PAPER_CASES "")
foreach(name monotonic-circle monotonic-oval cyclic-dense-circle cyclic-dense-oval cyclic-loose-circle cyclic-loose-oval)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cases/${name}.toml text)
  string(APPEND OVALDEM_PAPER_CASES "    {\"${name}\", R\"ovaldem_case(${text})ovaldem_case\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/${name}.toml)
endforeach()
configure_file(paper_cases.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/paper_cases.hpp @ONLY)

add_executable(ovaldem
  main.cpp
  demo.cpp
  shear_run.cpp
  render_command.cpp
  movie_command.cpp
  band_command.cpp
  plot_command.cpp
  series_csv.cpp
  paper_command.cpp
)
# Case files are parsed in their own library so the tests can use them.
add_library(ovaldem_cases case_file.cpp)
target_include_directories(ovaldem_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ovaldem_cases PUBLIC ovaldem_solver tomlplusplus::tomlplusplus)
target_link_libraries(ovaldem PRIVATE ovaldem_cases ovaldem_render CLI11::CLI11)
target_include_directories(ovaldem PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
