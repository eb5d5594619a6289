// SPDX-License-Identifier: MIT
// VTK XML PolyData with raw appended data (VTK file formats, "XML File
// Formats": header_type UInt64, each array a byte count then its values).

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "export/fields.hpp"
#include "export/formats.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::exports {

namespace {

// Arrays collected for one file: their XML tags with offsets into the
// appended block, and the block.
class Appended {
 public:
  template <class T>
  std::string array(const char* type, const std::string& name, int components, const std::vector<T>& values) {
    std::ostringstream tag;
    tag << "<DataArray type=\"" << type << "\"";
    if (!name.empty()) tag << " Name=\"" << name << "\"";
    tag << " NumberOfComponents=\"" << components << "\" NumberOfTuples=\""
        << values.size() / static_cast<std::size_t>(components) << "\" format=\"appended\" offset=\"" << data_.size()
        << "\"/>\n";
    const std::uint64_t bytes = values.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    append(values.data(), bytes);
    return tag.str();
  }
  const std::string& data() const { return data_; }

 private:
  void append(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
  std::string data_;
};

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The fields of one table (elements or contacts) as VTK arrays: vectors
// with z = 0, tensors 3x3 row-major.
std::string field_arrays(Appended& out, const solver::Snapshot& s, const std::vector<Field>& fields, std::size_t rows) {
  std::string tags;
  for (const Field& f : fields) {
    if (f.kind == FieldKind::kInteger) {
      std::vector<std::int64_t> v(rows);
      for (std::size_t r = 0; r < rows; ++r) v[r] = static_cast<std::int64_t>(f.value(s, r).v[0]);
      tags += out.array("Int64", f.name, 1, v);
      continue;
    }
    const int components = f.kind == FieldKind::kScalar ? 1 : f.kind == FieldKind::kVector ? 3 : 9;
    std::vector<double> v;
    v.reserve(rows * static_cast<std::size_t>(components));
    for (std::size_t r = 0; r < rows; ++r) {
      const FieldValue x = f.value(s, r);
      if (f.kind == FieldKind::kScalar) v.push_back(x.v[0]);
      if (f.kind == FieldKind::kVector) v.insert(v.end(), {x.v[0], x.v[1], 0.0});
      if (f.kind == FieldKind::kTensor) v.insert(v.end(), {x.v[0], x.v[2], 0.0, x.v[2], x.v[1], 0.0, 0.0, 0.0, x.v[3]});
    }
    tags += out.array("Float64", f.name, components, v);
  }
  return tags;
}

// The state's time, step and strain, which ParaView shows with the data.
std::string field_data(Appended& out, const solver::Snapshot& s) {
  std::string xml = "<FieldData>\n";
  xml += out.array("Float64", "TimeValue", 1, std::vector<double>{s.time});
  xml += out.array("Int64", "step", 1, std::vector<std::int64_t>{s.step});
  xml += out.array("Float64", "gamma", 1, std::vector<double>{s.gamma});
  xml += out.array("Float64", "tau", 1, std::vector<double>{s.tau});
  xml += out.array("Float64", "sigma_v", 1, std::vector<double>{s.sigma_v});
  xml += out.array("Float64", "thickness", 1, std::vector<double>{s.network.thickness});
  return xml + "</FieldData>\n";
}

// A PolyData file of points, and of vertices or of lines between pairs of them.
void write_polydata(const std::filesystem::path& path, Appended& out, const std::string& field_data_xml,
                    const std::vector<double>& points, bool lines, const std::string& point_data,
                    const std::string& cell_data) {
  const std::size_t n_points = points.size() / 3;
  const std::size_t cells = lines ? n_points / 2 : n_points;
  const std::size_t per_cell = lines ? 2 : 1;
  std::vector<std::int64_t> connectivity(n_points), offsets(cells);
  for (std::size_t k = 0; k < n_points; ++k) connectivity[k] = static_cast<std::int64_t>(k);
  for (std::size_t c = 0; c < cells; ++c) offsets[c] = static_cast<std::int64_t>((c + 1) * per_cell);
  const std::string points_xml = "<Points>\n" + out.array("Float64", "Points", 3, points) + "</Points>\n";
  std::string cells_xml = out.array("Int64", "connectivity", 1, connectivity);
  cells_xml += out.array("Int64", "offsets", 1, offsets);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<PolyData>\n"
      << field_data_xml << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"" << (lines ? 0 : cells)
      << "\" NumberOfLines=\"" << (lines ? cells : 0) << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "<PointData>\n"
      << point_data << "</PointData>\n"
      << "<CellData>\n"
      << cell_data << "</CellData>\n"
      << points_xml << (lines ? "<Lines>\n" : "<Verts>\n") << cells_xml << (lines ? "</Lines>\n" : "</Verts>\n")
      << "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_" << out.data() << "\n</AppendedData>\n</VTKFile>\n";
  solver::write_text_file(path, xml.str());
}

}  // namespace

void write_vtk(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem) {
  {  // The elements: a point each at its centre.
    Appended out;
    const std::string fd = field_data(out, s);
    std::vector<double> points;
    for (std::size_t i = 0; i < s.size(); ++i) points.insert(points.end(), {s.x[i], s.y[i], 0.0});
    const std::string pd = field_arrays(out, s, element_fields(), s.size());
    write_polydata(dir / (stem + ".elements.vtp"), out, fd, points, false, pd, "");
  }
  {  // The contacts: from i's centre to j's image near it, or to the plate.
    Appended out;
    const std::string fd = field_data(out, s);
    std::vector<double> points;
    for (const solver::Contact& c : s.network.contacts) {
      const auto i = static_cast<std::size_t>(c.i);
      points.insert(points.end(), {s.x[i], s.y[i], 0.0, c.jx, c.jy, 0.0});
    }
    const std::string cd = field_arrays(out, s, contact_fields(), s.network.contacts.size());
    write_polydata(dir / (stem + ".contacts.vtp"), out, fd, points, true, "", cd);
  }
  {  // The plates: lines across the cell.
    Appended out;
    const std::string fd = field_data(out, s);
    std::vector<double> points = {0.0, s.y_bottom, 0.0, s.width, s.y_bottom, 0.0};
    std::vector<std::int64_t> side = {0};
    if (s.has_top) {
      points.insert(points.end(), {0.0, s.y_top, 0.0, s.width, s.y_top, 0.0});
      side.push_back(1);
    }
    const std::string cd = out.array("Int64", "side", 1, side);
    write_polydata(dir / (stem + ".plates.vtp"), out, fd, points, true, "", cd);
  }
}

void finish_vtk(const std::filesystem::path& dir, const std::vector<SeriesEntry>& series) {
  for (const char* part : {"elements", "contacts", "plates"})
    for (const bool strain : {false, true}) {
      std::ostringstream xml;
      xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
      for (const SeriesEntry& e : series)
        xml << "<DataSet timestep=\"" << exact(strain ? e.gamma : e.time) << "\" part=\"0\" file=\""
            << xml_escaped(e.stem) << "." << part << ".vtp\"/>\n";
      xml << "</Collection>\n</VTKFile>\n";
      solver::write_text_file(dir / (std::string(part) + (strain ? ".gamma.pvd" : ".pvd")), xml.str());
    }
}

}  // namespace ovaldem::exports
