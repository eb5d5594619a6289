# SPDX-License-Identifier: MIT
# The measurements of a sheared specimen, after the step: the shear zone's
# profiles and widths, incremental (strain-window) fields and the active
# band. Post-processing over the solver's snapshots (Eigen and the solver
# only): the step never calls them; the renderer, the run library and the
# faces do. Reads no file (run/state_windows.hpp does, for a run's states).
ovaldem_library(ovaldem_analysis
  shear_zone.cpp
  strain_window.cpp
  active_band.cpp
  band_voids.cpp
)
target_link_libraries(ovaldem_analysis PUBLIC ovaldem_solver)
