// SPDX-License-Identifier: MIT
// CSV tables of a snapshot: a header row of column names, then a row per
// element (by id) or per contact, numbers in shortest exact form.

#include <charconv>
#include <string>

#include "export/fields.hpp"
#include "export/formats.hpp"
#include "solver/output_file.hpp"

namespace ovaldem::exports {

namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string table(const solver::Snapshot& s, const std::vector<Field>& fields, std::size_t rows,
                  const std::string& geometry,
                  void (*geometry_row)(const solver::Snapshot&, std::size_t, std::string&)) {
  std::string out = geometry;
  for (const Field& f : fields)
    for (const std::string& suffix : component_suffixes(f.kind)) {
      out += ',';
      out += f.name;
      out += suffix;
    }
  out += "\n";
  for (std::size_t r = 0; r < rows; ++r) {
    geometry_row(s, r, out);
    for (const Field& f : fields) {
      const FieldValue x = f.value(s, r);
      for (std::size_t c = 0; c < component_suffixes(f.kind).size(); ++c) {
        out += ",";
        if (f.kind == FieldKind::kInteger)
          out += std::to_string(static_cast<long long>(x.v[0]));
        else
          append_number(out, x.v[c]);
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace

void write_csv_tables(const solver::Snapshot& s, const std::filesystem::path& dir, const std::string& stem) {
  solver::write_text_file(
      dir / (stem + ".elements.csv"),
      table(s, element_fields(), s.size(), "x,y", [](const solver::Snapshot& q, std::size_t i, std::string& out) {
        append_number(out, q.x[i]);
        out += ",";
        append_number(out, q.y[i]);
      }));
  solver::write_text_file(dir / (stem + ".contacts.csv"),
                          table(s, contact_fields(), s.network.contacts.size(), "xi,yi,xj,yj",
                                [](const solver::Snapshot& q, std::size_t k, std::string& out) {
                                  const solver::Contact& c = q.network.contacts[k];
                                  const auto i = static_cast<std::size_t>(c.i);
                                  for (double v : {q.x[i], q.y[i], c.jx}) {
                                    append_number(out, v);
                                    out += ",";
                                  }
                                  append_number(out, c.jy);
                                }));
}

}  // namespace ovaldem::exports
