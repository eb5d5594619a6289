// SPDX-License-Identifier: MIT
// ovaldem.Case: a case file's case, checked as `ovaldem run` checks it,
// to and from a dict of its sections and keys, one key changed at a time.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <toml++/toml.h>

#include <sstream>

#include "apps/python/bindings.hpp"
#include "run/case_file.hpp"

namespace ovaldem::python {
namespace {

// A Python value as a TOML node.
void insert_toml(toml::table& t, const std::string& key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) {
    t.insert_or_assign(key, v.cast<bool>());
  } else if (py::isinstance<py::int_>(v)) {
    t.insert_or_assign(key, v.cast<std::int64_t>());
  } else if (py::isinstance<py::float_>(v)) {
    t.insert_or_assign(key, v.cast<double>());
  } else if (py::isinstance<py::str>(v)) {
    t.insert_or_assign(key, v.cast<std::string>());
  } else if (py::isinstance<py::dict>(v)) {
    toml::table inner;
    for (const auto& [k, x] : v.cast<py::dict>()) insert_toml(inner, py::str(k), x);
    t.insert_or_assign(key, std::move(inner));
  } else {
    throw run::CaseError("case dict: " + key + ": a number, string, boolean or table, not " +
                             std::string(py::str(py::type::of(v).attr("__name__"))),
                         key, "a number, string, boolean or table");
  }
}

run::Case case_of_dict(const py::dict& d) {
  toml::table t;
  for (const auto& [k, v] : d) insert_toml(t, py::str(k), v);
  std::ostringstream text;
  text << t << "\n";
  return run::parse_case(text.str(), "case dict");
}

// A TOML node as a Python value.
py::object python_of(const toml::node& n) {
  if (const toml::table* t = n.as_table()) {
    py::dict d;
    for (const auto& [k, v] : *t) d[py::str(std::string(k.str()))] = python_of(v);
    return d;
  }
  if (const auto* b = n.as_boolean()) return py::bool_(b->get());
  if (const auto* i = n.as_integer()) return py::int_(i->get());
  if (const auto* f = n.as_floating_point()) return py::float_(f->get());
  if (const auto* s = n.as_string()) return py::str(s->get());
  throw std::invalid_argument("the case holds a value a dict cannot (arrays, dates)");
}

py::dict dict_of(const run::Case& c) { return python_of(toml::parse(c.text)).cast<py::dict>(); }

// The case with "section.key" set to a value each, checked as a case file.
run::Case replaced(const run::Case& c, const py::dict& changes) {
  py::dict d = dict_of(c);
  for (const auto& [k, v] : changes) {
    const std::string key = py::str(k);
    py::dict at = d;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
      const py::str part(key.substr(start, dot - start));
      if (!at.contains(part)) at[part] = py::dict();
      if (!py::isinstance<py::dict>(at[part]))
        throw run::CaseError("replace: " + key + ": " + std::string(part) + " is a key, not a section", key,
                             "a section");
      at = at[part].cast<py::dict>();
    }
    at[py::str(key.substr(start))] = v;
  }
  return case_of_dict(d);
}

}  // namespace

void define_case(py::module_& m) {
  py::class_<run::Case>(m, "Case", "A case as a case file (TOML) gives it, checked as `ovaldem run` checks it.")
      .def_readonly("name", &run::Case::name, "The case's name (its runs go to out/NAME by default).")
      .def_readonly("text", &run::Case::text, "The case as TOML text.")
      .def_readwrite("threads", &run::Case::threads, "The threads that step the solver; 0 lets ovaldem choose.")
      .def_static(
          "from_file", [](const fs::path& path) { return run::load_case(must_exist(path)); }, py::arg("path"),
          "Reads a case file.\n\nParameters\n----------\npath : str or os.PathLike\n    A case file (TOML).\n\n"
          "Raises\n------\nFileNotFoundError\n    When it is not there.\nCaseError\n    A key unknown or out "
          "of range, named with its file and line.")
      .def_static("from_toml", &run::parse_case, py::arg("text"), py::arg("name") = "case text",
                  "Parses a case from TOML text; `name` is what errors call it.")
      .def_static("from_dict", &case_of_dict, py::arg("case"),
                  "A case from a dict of the case file's sections and keys (as tomllib reads one).")
      .def("to_dict", &dict_of, "The case as a dict of its sections and keys (as tomllib reads its text).")
      .def("replace", &replaced, py::arg("changes"),
           "A copy with keys changed.\n\nParameters\n----------\nchanges : dict of str\n    Dotted keys and their "
           "values, e.g. {\"elements.flatness\": 0.8, \"name\": \"flat\"}.\n\nRaises\n------\nCaseError\n    A key "
           "the case files do not have, or a value out of its range, named as `ovaldem run` names it.")
      .def("__repr__", [](const run::Case& c) { return "<ovaldem.Case " + c.name + ">"; });
}

}  // namespace ovaldem::python
