find_package(CLI11 CONFIG REQUIRED)

add_executable(ovaldem
  main.cpp
  demo.cpp
)
target_link_libraries(ovaldem PRIVATE ovaldem_solver CLI11::CLI11)
