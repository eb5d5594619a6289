// A LAMMPS text dump (LAMMPS manual, "dump custom"): the columns that
// `read_dump` and OVITO take by name, then the element fields.

#include <cmath>
#include <cstdio>
#include <string>

#include "export/fields.hpp"
#include "export/formats.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::exports {

namespace {

void number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  out += buf;
}

}  // namespace

void write_lammps_dump(const Snapshot& s, const std::filesystem::path& dir, const std::string& stem) {
  double top = s.y_top;
  if (!s.has_top)
    for (std::size_t i = 0; i < s.size(); ++i) top = std::max(top, s.y[i] + s.a[i]);
  double half_depth = 0.0;  // z bounds around the plane, as wide as the largest element
  for (std::size_t i = 0; i < s.size(); ++i) half_depth = std::max(half_depth, s.a[i]);
  std::string out = "ITEM: TIMESTEP\n" + std::to_string(s.step) + "\nITEM: NUMBER OF ATOMS\n" +
                    std::to_string(s.size()) + "\nITEM: BOX BOUNDS pp ff pp\n";
  number(out, 0.0);
  number(out, s.width);
  out += "\n";
  number(out, s.y_bottom);
  number(out, top);
  out += "\n";
  number(out, -half_depth);
  number(out, half_depth);
  out += "\nITEM: ATOMS id type x y z shapex shapey shapez quatw quati quatj quatk vx vy vz";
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
    // Shape as diameters (LAMMPS's convention since 2020); the long axis
    // turned by theta about z: the quaternion (cos theta/2, 0, 0, sin theta/2).
    for (double v : {s.x[i], s.y[i], 0.0, 2 * s.a[i], 2 * s.b[i], 2 * s.b[i], std::cos(0.5 * s.theta[i]), 0.0, 0.0,
                     std::sin(0.5 * s.theta[i]), s.vx[i], s.vy[i], 0.0})
      number(out, v);
    for (const Field& f : fields) {
      if (std::string(f.name) == "id") continue;
      const FieldValue x = f.value(s, i);
      for (std::size_t c = 0; c < component_suffixes(f.kind).size(); ++c) number(out, x.v[c]);
    }
    out += "\n";
  }
  write_text_file(dir / (stem + ".dump"), out);
}

}  // namespace ovaldem::exports
