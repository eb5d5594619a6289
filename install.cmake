# SPDX-License-Identifier: MIT
# What `cmake --install` puts under the prefix (GNUInstallDirs):
#   bin/ovaldem
#   lib/libovaldem_{solver,analysis,render,export,run}.a
#   include/ovaldem/{solver,analysis,render,export,run}/*.hpp: the public API
#       (-I include/ovaldem, so that the headers' own "solver/..." includes
#       resolve, and nothing lands beside other projects' headers in
#       include/), the headers listed below and nothing else: the step's
#       pool, sums, kernels and schedule, the movie's encoder and panels,
#       the sweep's machinery stay inside (tests/install compiles every
#       installed header from the prefix alone, so the list stays closed)
#   lib/cmake/ovaldem/  ovaldemConfig.cmake: find_package(ovaldem) gives
#       ovaldem::solver, ovaldem::analysis, ovaldem::render, ovaldem::export and
#       ovaldem::run,
#       their dependencies found by the config
#   share/ovaldem/{cases,studies}, share/man/man1/ovaldem.1,
#   share/bash-completion/completions/ovaldem
include(CMakePackageConfigHelpers)
set(OVALDEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ovaldem)

# A library, its public headers (HEADERS, names without .hpp), and its export
# set (ovaldem-LIB-targets.cmake).
function(ovaldem_install_library target name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "HEADERS")
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT ovaldem-${name}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  list(TRANSFORM arg_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/${name}/)
  list(TRANSFORM arg_HEADERS APPEND .hpp)
  install(FILES ${arg_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ovaldem/${name})
  install(EXPORT ovaldem-${name}-targets NAMESPACE ovaldem:: DESTINATION ${OVALDEM_CMAKE_DIR})
endfunction()

# The world and its parts, preparation, the shear test, state files, snapshots.
ovaldem_install_library(ovaldem_solver solver HEADERS
  world particles plate contact_law rolling_law energy neighbor_list collide pair_results specimen scenes measures shear_test
  state_io snapshot contact_network snapshot_sink provenance)
ovaldem_install_library(ovaldem_analysis analysis HEADERS shear_zone strain_window active_band band_voids)
if(NOT OVALDEM_SOLVER_ONLY)
  # Figures (their renderer and quantities), PNGs, colour maps, plots, frames' bands.
  ovaldem_install_library(ovaldem_render render HEADERS
    figure ellipse_renderer gl_context quantity image png_io colormap plot ticks frame_band)
  ovaldem_install_library(ovaldem_export export HEADERS formats export_sink fields)
  # Cases and studies, runs and their folders, and what the commands make of them.
  ovaldem_install_library(ovaldem_run run HEADERS
    case_file study_file sweep_table run_case stepped_run run_directory progress summary series_csv json_file
    band_measurement state_figure state_export state_movie plot_figure)
  install(TARGETS ovaldem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/cases ${PROJECT_SOURCE_DIR}/apps/studies
          DESTINATION ${CMAKE_INSTALL_DATADIR}/ovaldem)
  if(TARGET ovaldem_man)
    install(FILES ${CMAKE_BINARY_DIR}/ovaldem.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
  install(FILES ${CMAKE_BINARY_DIR}/ovaldem.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ovaldem)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/ovaldemConfig.cmake.in ${CMAKE_BINARY_DIR}/ovaldemConfig.cmake
                              INSTALL_DESTINATION ${OVALDEM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ovaldemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ovaldemConfig.cmake ${CMAKE_BINARY_DIR}/ovaldemConfigVersion.cmake
        DESTINATION ${OVALDEM_CMAKE_DIR})
