// SPDX-License-Identifier: MIT
// ovaldem.State: a state file (or a state a run hands over) as numpy
// arrays, column for column what `ovaldem export --format csv` writes: the
// arrays come from the exporters' one registry of fields (export/fields.hpp).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "apps/python/bindings.hpp"
#include "export/fields.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::python {
namespace {

State load(const fs::path& file) {
  const std::string path = must_exist(file);
  const solver::SavedState saved = solver::load_state(path);
  return {path, solver::make_snapshot(saved.world, saved.shear ? &*saved.shear : nullptr, file.stem().string())};
}

py::array_t<double> array_of(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// The columns of a table as `ovaldem export --format csv` names them (the
// geometry first, then each field's components), each a numpy array.
py::dict table(const solver::Snapshot& s, const std::vector<exports::Field>& fields, std::size_t rows,
               const std::vector<std::pair<std::string, std::vector<double>>>& geometry) {
  py::dict out;
  for (const auto& [name, values] : geometry) out[py::str(name)] = array_of(values);
  for (const exports::Field& f : fields) {
    const std::vector<std::string> suffixes = exports::component_suffixes(f.kind);
    std::vector<std::vector<double>> columns(suffixes.size(), std::vector<double>(rows));
    for (std::size_t r = 0; r < rows; ++r) {
      const exports::FieldValue x = f.value(s, r);
      for (std::size_t c = 0; c < suffixes.size(); ++c) columns[c][r] = x.v[c];
    }
    for (std::size_t c = 0; c < suffixes.size(); ++c) {
      const std::string name = f.name + suffixes[c];
      if (f.kind == exports::FieldKind::kInteger) {
        py::array_t<long long> ints(rows);
        for (std::size_t r = 0; r < rows; ++r) ints.mutable_at(r) = static_cast<long long>(columns[c][r]);
        out[py::str(name)] = ints;
      } else {
        out[py::str(name)] = array_of(columns[c]);
      }
    }
  }
  return out;
}

py::dict elements(const State& st) {
  return table(st.snap, exports::element_fields(), st.snap.size(), {{"x", st.snap.x}, {"y", st.snap.y}});
}

py::dict contacts(const State& st) {
  const solver::Snapshot& s = st.snap;
  std::vector<double> xi, yi, xj, yj;
  for (const solver::Contact& c : s.network.contacts) {
    xi.push_back(s.x[static_cast<std::size_t>(c.i)]);
    yi.push_back(s.y[static_cast<std::size_t>(c.i)]);
    xj.push_back(c.jx);
    yj.push_back(c.jy);
  }
  return table(s, exports::contact_fields(), s.network.contacts.size(),
               {{"xi", xi}, {"yi", yi}, {"xj", xj}, {"yj", yj}});
}

py::object to_pandas(const py::dict& columns) { return py::module_::import("pandas").attr("DataFrame")(columns); }

}  // namespace

std::string must_exist(const fs::path& p) {
  if (!fs::exists(p)) throw MissingFile(p);
  return p.string();
}

void define_state(py::module_& m) {
  py::class_<State>(m, "State",
                    "A saved state, or one a run hands its callback: its elements and contacts as numpy arrays in id "
                    "order, as `ovaldem export --format csv` writes them.")
      .def_readonly("path", &State::path, "The file it was loaded from; None for a state a run handed over.")
      .def_property_readonly(
          "step", [](const State& s) { return s.snap.step; }, "Steps since the world began.")
      .def_property_readonly(
          "time", [](const State& s) { return s.snap.time; }, "Time since the world began [s].")
      .def_property_readonly(
          "gamma", [](const State& s) { return s.snap.gamma; }, "Shear strain (0.1 = 10%).")
      .def_property_readonly(
          "width", [](const State& s) { return s.snap.width; }, "The periodic cell's width [m].")
      .def_property_readonly(
          "y_bottom", [](const State& s) { return s.snap.y_bottom; }, "The bottom plate [m].")
      .def_property_readonly(
          "y_top", [](const State& s) { return s.snap.y_top; }, "The top plate [m].")
      .def_property_readonly(
          "sheared", [](const State& s) { return s.snap.has_reference; },
          "Whether displacements count from a shear's start.")
      .def("__len__", [](const State& s) { return s.snap.size(); })
      .def("elements", &elements,
           "The elements' table.\n\nReturns\n-------\ndict of str to numpy.ndarray\n    x, y [m] and every field of "
           "`ovaldem export --format csv`, named and in the units of its header.")
      .def("contacts", &contacts,
           "The contacts' table (pairs, then plates).\n\nReturns\n-------\ndict of str to numpy.ndarray\n    xi, yi, "
           "xj, yj [m] and every field of the CSV export's contacts file.")
      .def(
          "elements_frame", [](const State& s) { return to_pandas(elements(s)); }, "elements() as a pandas DataFrame.")
      .def(
          "contacts_frame", [](const State& s) { return to_pandas(contacts(s)); }, "contacts() as a pandas DataFrame.")
      .def("__repr__", [](const State& s) {
        return "<ovaldem.State " + std::to_string(s.snap.size()) + " elements, gamma " + std::to_string(s.snap.gamma) +
               (s.path ? ", " + *s.path : "") + ">";
      });
  m.def("load_state", &load, py::arg("path"),
        "Reads a state file.\n\nParameters\n----------\npath : str or os.PathLike\n    A state file of `ovaldem run`, "
        "`prepare` or `shear` (final.state, states/state_*.bin).\n\nReturns\n-------\nState\n\nRaises\n------\n"
        "FileNotFoundError\n    When the file is not there.");
}

}  // namespace ovaldem::python
