// SPDX-License-Identifier: MIT
#pragma once
// The export formats, once (one registry): what `ovaldem export
// --format` and `run --export-format` accept, and the writer of each.
//   vtk   VTK XML PolyData, raw binary appended, as ParaView writes it: per
//         state S, S.elements.vtp (a point per element, element_fields()),
//         S.contacts.vtp (a line per contact from i's centre to j's image
//         or to the plate, contact_fields() as cell data), S.plates.vtp;
//         and collections over the series, elements.pvd, contacts.pvd,
//         plates.pvd with the time [s] as timestep value, and *.gamma.pvd
//         with the shear strain.
//   dump  a LAMMPS text dump per state, S.dump: ITEM: TIMESTEP, NUMBER OF
//         ATOMS, BOX BOUNDS pp ff pp, ATOMS id type x y z, the ellipsoid
//         columns OVITO reads (shapex..z diameters, quatw..k), then the
//         element fields.
//   csv   S.elements.csv and S.contacts.csv, a row each, for pandas.
// Every file is written under a temporary name and renamed; the
// collections only after the last state.

#include <filesystem>
#include <string>
#include <vector>

#include "solver/snapshot.hpp"

namespace ovaldem::exports {

// One state of a series, as the collections list it.
struct SeriesEntry {
  std::string stem;
  long step;
  double time, gamma;
};

struct ExportFormat {
  const char* key;
  const char* description;
  void (*write)(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem);
  // After the last state (may do nothing).
  void (*finish)(const std::filesystem::path& dir, const std::vector<SeriesEntry>& series);
};

const std::vector<ExportFormat>& export_formats();
// Throws std::invalid_argument naming the key and the formats there are.
const ExportFormat& export_format(const std::string& key);

void write_vtk(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem);
void finish_vtk(const std::filesystem::path& dir, const std::vector<SeriesEntry>& series);
void write_lammps_dump(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem);
void write_csv_tables(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem);

}  // namespace ovaldem::exports
