// SPDX-License-Identifier: MIT
// A LAMMPS text dump (LAMMPS manual, "dump custom"): the columns that
// `read_dump` and OVITO take by name, then the element fields.
//
// The geometry's columns are named as OVITO 3's LAMMPS dump importer maps
// them without a custom mapping (LAMMPSTextDumpImporter.cpp,
// generateAutomaticColumnMapping; docs/exports.md has the table):
// x y -> Position.X/Y, and no z, so that OVITO takes the cell as 2D;
// radius -> Radius; c_shape[1..3] -> Aspherical Shape, which OVITO reads as
// semi-axes; c_orient[1..4] -> Orientation in OVITO's component order
// (X, Y, Z, W), where LAMMPS's quatw quati quatj quatk are (W, X, Y, Z).
// LAMMPS's read_dump takes id, type, x, y, vx and vy by name.

#include <cmath>
#include <cstdio>
#include <string>

#include "export/fields.hpp"
#include "export/formats.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::exports {

namespace {

void append_column(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  out += buf;
}

}  // namespace

void write_lammps_dump(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem) {
  double top = s.y_top;
  if (!s.has_top)
    for (std::size_t i = 0; i < s.size(); ++i) top = std::max(top, s.y[i] + s.a[i]);
  double half_depth = 0.0;  // z bounds around the plane, as wide as the largest element
  for (std::size_t i = 0; i < s.size(); ++i) half_depth = std::max(half_depth, s.a[i]);
  std::string out = "ITEM: TIMESTEP\n" + std::to_string(s.step) + "\nITEM: NUMBER OF ATOMS\n" +
                    std::to_string(s.size()) + "\nITEM: BOX BOUNDS pp ff pp\n";
  append_column(out, 0.0);
  append_column(out, s.width);
  out += "\n";
  append_column(out, s.y_bottom);
  append_column(out, top);
  out += "\n";
  append_column(out, -half_depth);
  append_column(out, half_depth);
  out +=
      "\nITEM: ATOMS id type x y radius c_shape[1] c_shape[2] c_shape[3] c_orient[1] c_orient[2] c_orient[3] "
      "c_orient[4] vx vy";
  // id: LAMMPS counts from 1; type: 1 free, 2 and 3 the glued layers.
  const std::vector<Field>& fields = element_fields();
  for (const Field& f : fields)
    if (std::string(f.name) != "id")
      for (const std::string& suffix : component_suffixes(f.kind)) {
        out += ' ';
        out += f.name;
        out += suffix;
      }
  out += "\n";
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += std::to_string(i + 1) + " " + std::to_string(1 + s.layer[i]);
    // radius: the circle of the same area, sqrt(a b); the shape's semi-axes
    // (a, b, b: the ellipse extruded by its minor axis); the long axis turned
    // by theta about z: the quaternion (X, Y, Z, W) = (0, 0, sin theta/2, cos theta/2).
    for (double v : {s.x[i], s.y[i], std::sqrt(s.a[i] * s.b[i]), s.a[i], s.b[i], s.b[i], 0.0, 0.0,
                     std::sin(0.5 * s.theta[i]), std::cos(0.5 * s.theta[i]), s.vx[i], s.vy[i]})
      append_column(out, v);
    for (const Field& f : fields) {
      if (std::string(f.name) == "id") continue;
      const FieldValue x = f.value(s, i);
      for (std::size_t c = 0; c < component_suffixes(f.kind).size(); ++c) append_column(out, x.v[c]);
    }
    out += "\n";
  }
  solver::write_text_file(dir / (stem + ".dump"), out);
}

}  // namespace ovaldem::exports
