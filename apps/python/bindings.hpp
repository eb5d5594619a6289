// SPDX-License-Identifier: MIT
#pragma once
// What the binding files of the extension `ovaldem._ovaldem` share: a
// state as Python holds it, a figure, and paths that must exist. The
// package's Python half (apps/python/ovaldem/__init__.py) gives each a
// Python signature and its documentation.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_io.hpp"
#include "run/case_file.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::python {

namespace py = pybind11;
namespace fs = std::filesystem;

// A file or folder a function reads that is not there: Python's
// FileNotFoundError (ovaldem.MissingFileError), naming it.
struct MissingFile : std::runtime_error {
  explicit MissingFile(const fs::path& p) : std::runtime_error("no such file or folder: " + p.string()) {}
};

// The path as text, once it is known to exist.
std::string must_exist(const fs::path& p);

// A state: the snapshot the arrays are read from, in id order, and the
// file it came from (none for one a callback or a Simulation hands over).
struct State {
  std::optional<std::string> path;
  solver::Snapshot snap;
};

// A figure as `ovaldem render` or `ovaldem plot` writes it.
struct Figure {
  render::Image image;
  render::Metadata metadata;
  int dpi = 300;
  std::optional<std::pair<double, double>> range;  // render's colour range
  std::string png() const { return render::encode_png(image, metadata, dpi); }
};

void define_state(py::module_& m);
void define_figures(py::module_& m);
void define_case(py::module_& m);
void define_runs(py::module_& m);

}  // namespace ovaldem::python
