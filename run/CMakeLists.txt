# SPDX-License-Identifier: MIT
# The run library: case and study files, preparing and shearing a case with
# its outputs, the summary, the run directory and resume, series CSV,
# interrupts and progress, a study's points and tables. Between the solver,
# renderer and exporters below and the faces (apps/) above.
find_package(tomlplusplus REQUIRED)

# The paper's six cases, compiled in (for `ovaldem paper` and studies whose
# base is one of them).
set(OVALDEM_PAPER_CASES "")
foreach(name monotonic-circle monotonic-oval cyclic-dense-circle cyclic-dense-oval cyclic-loose-circle cyclic-loose-oval)
  set(file ${PROJECT_SOURCE_DIR}/apps/cases/${name}.toml)
  file(READ ${file} text)
  string(APPEND OVALDEM_PAPER_CASES "    {\"${name}\", R\"ovaldem_case(${text})ovaldem_case\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(paper_cases.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/run/paper_cases.hpp @ONLY)

ovaldem_library(ovaldem_run
  toml_file.cpp
  case_file.cpp
  reference.cpp
  study_file.cpp
  run_directory.cpp
  series_csv.cpp
  interrupt.cpp
  interval.cpp
  json_file.cpp
  summary.cpp
  state_windows.cpp
  state_figure.cpp
  state_movie.cpp
  state_export.cpp
  band_measurement.cpp
  plot_figure.cpp
  output_series.cpp
  output_states.cpp
  output_frames.cpp
  output_exports.cpp
  output_snapshots.cpp
  output_watcher.cpp
  run_case.cpp
  stepped_run.cpp
  point_status.cpp
  shared_specimen.cpp
  sweep_table.cpp
  sweep_plot.cpp
  child_process.cpp
)
target_include_directories(ovaldem_run PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(ovaldem_run PUBLIC ovaldem_solver ovaldem_analysis ovaldem_render ovaldem_export tomlplusplus::tomlplusplus
                                         nlohmann_json::nlohmann_json)
