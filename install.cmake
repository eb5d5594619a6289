# SPDX-License-Identifier: MIT
# What `cmake --install` puts under the prefix (GNUInstallDirs):
#   bin/ovaldem
#   lib/libovaldem_{solver,analysis,render,export,run}.a
#   include/ovaldem/{solver,analysis,render,export,run}/*.hpp  (-I include/ovaldem, so
#       that the headers' own "solver/..." includes resolve, and nothing
#       lands beside other projects' headers in include/)
#   lib/cmake/ovaldem/  ovaldemConfig.cmake: find_package(ovaldem) gives
#       ovaldem::solver, ovaldem::analysis, ovaldem::render, ovaldem::export and
#       ovaldem::run,
#       their dependencies found by the config
#   share/ovaldem/{cases,studies}, share/man/man1/ovaldem.1,
#   share/bash-completion/completions/ovaldem
include(CMakePackageConfigHelpers)
set(OVALDEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ovaldem)

# A library, its headers, and its export set (ovaldem-LIB-targets.cmake).
function(ovaldem_install_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT ovaldem-${name}-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${name}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ovaldem/${name}
          FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT ovaldem-${name}-targets NAMESPACE ovaldem:: DESTINATION ${OVALDEM_CMAKE_DIR})
endfunction()

ovaldem_install_library(ovaldem_solver solver)
ovaldem_install_library(ovaldem_analysis analysis)
if(NOT OVALDEM_SOLVER_ONLY)
  ovaldem_install_library(ovaldem_render render)
  ovaldem_install_library(ovaldem_export export)
  ovaldem_install_library(ovaldem_run run)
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
