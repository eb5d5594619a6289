# SPDX-License-Identifier: MIT
# The exporters: snapshots to data files other tools read (VTK for ParaView,
# LAMMPS dumps for OVITO, CSV tables for pandas), and a sink that writes
# them as a run goes. A peer of the renderer: it needs only the solver.
ovaldem_library(ovaldem_export
  fields.cpp
  formats.cpp
  vtk_writer.cpp
  lammps_dump.cpp
  csv_tables.cpp
  export_sink.cpp
)
target_link_libraries(ovaldem_export PUBLIC ovaldem_solver)
