find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)

add_executable(ovaldem
  main.cpp
  demo.cpp
  shear_run.cpp
  render_command.cpp
)
# Case files are parsed in their own library so the tests can use them.
add_library(ovaldem_cases case_file.cpp)
target_include_directories(ovaldem_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ovaldem_cases PUBLIC ovaldem_solver tomlplusplus::tomlplusplus)
target_link_libraries(ovaldem PRIVATE ovaldem_cases ovaldem_render CLI11::CLI11)
