// SPDX-License-Identifier: MIT
#include "export/formats.hpp"

#include <stdexcept>

namespace ovaldem::exports {

namespace {
void nothing_to_finish(const std::filesystem::path&, const std::vector<SeriesEntry>&) {}
}  // namespace

const std::vector<ExportFormat>& export_formats() {
  static const std::vector<ExportFormat> formats = {
      {"vtk", "VTK XML PolyData (.vtp) and .pvd collections, for ParaView", write_vtk, finish_vtk},
      {"dump", "LAMMPS text dump with ellipsoid columns, for OVITO", write_lammps_dump, nothing_to_finish},
      {"csv", "one CSV row per element and per contact, for pandas", write_csv_tables, nothing_to_finish},
  };
  return formats;
}

const ExportFormat& export_format(const std::string& key) {
  std::string all;
  for (const ExportFormat& f : export_formats()) {
    if (key == f.key) return f;
    all += (all.empty() ? "" : ", ") + std::string(f.key);
  }
  throw std::invalid_argument("unknown export format '" + key + "' (use " + all + ")");
}

}  // namespace ovaldem::exports
