// SPDX-License-Identifier: MIT
// The extension `ovaldem._ovaldem`: the C++ half of `import ovaldem`, a face
// over the run library as the command line is. Its binding files define
// the types and the commands; the package's Python half
// (apps/python/ovaldem/__init__.py) gives them signatures, defaults,
// progress bars and documentation.

#include "apps/python/bindings.hpp"
#include "run/run_directory.hpp"
#include "solver/provenance.hpp"

PYBIND11_MODULE(_ovaldem, m) {
  using namespace ovaldem::python;
  m.doc() = "The C++ half of the ovaldem package (import ovaldem, not this)";
  m.attr("__version__") = OVALDEM_VERSION;
  m.attr("__commit__") = ovaldem::solver::provenance().commit;  // the build's (solver/provenance.hpp)
  // ovaldem.Error, and beneath it each error that has a standard kind as a
  // subclass of that kind too: `except FileNotFoundError` catches a missing file.
  static py::exception<void> error(m, "Error", PyExc_Exception);
  static py::exception<void> case_error(m, "CaseError", py::make_tuple(error, py::handle(PyExc_ValueError)));
  static py::exception<void> missing(m, "MissingFileError", py::make_tuple(error, py::handle(PyExc_FileNotFoundError)));
  static py::exception<void> run_exists(m, "RunExistsError", py::make_tuple(error, py::handle(PyExc_FileExistsError)));
  error.doc() = "The base of every error of ovaldem's own.";
  case_error.doc() = "A case (a file, TOML text or a dict) that `ovaldem run` would refuse: the message names the key.";
  missing.doc() = "A file or folder a call reads that is not there.";
  run_exists.doc() = "A run directory that holds a run, given without resume=True or overwrite=True.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ovaldem::run::CaseError& e) {
      case_error(e.what());
    } catch (const MissingFile& e) {
      missing(e.what());
    } catch (const ovaldem::run::RunDirectoryTaken& e) {
      run_exists(
          (e.dir.string() + " holds " + e.held + ": resume=True goes on from it, overwrite=True replaces it").c_str());
    }
  });
  define_state(m);
  define_figures(m);
  define_case(m);
  define_runs(m);
}
