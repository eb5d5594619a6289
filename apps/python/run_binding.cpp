// SPDX-License-Identifier: MIT
// Runs from Python: run() (what `ovaldem run` writes, byte for byte) and
// Simulation (a case a piece at a time, run/stepped_run.hpp), with a
// callback that watches the shear and may stop it, progress handed to a
// Python callable (the package's progress bars), and Ctrl-C as
// KeyboardInterrupt.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "apps/python/bindings.hpp"
#include "run/case_file.hpp"
#include "run/interrupt.hpp"
#include "run/point_status.hpp"
#include "run/run_case.hpp"
#include "run/series_csv.hpp"
#include "run/shared_specimen.hpp"
#include "run/stepped_run.hpp"
#include "run/study_file.hpp"
#include "run/sweep_table.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::python {
namespace {

using run::Existing;
using run::RunWatcher;

State state_of(const solver::World& w, const solver::ShearState* shear, const std::string& title = "") {
  return {std::nullopt, solver::make_snapshot(w, shear, title)};
}

// progress(stage, fraction) from the solver's thread, under the GIL; None: no progress.
run::ProgressBar::Sink sink_of(const py::object& progress) {
  if (progress.is_none()) return {};
  return [progress](const std::string& stage, double fraction) {
    py::gil_scoped_acquire gil;
    progress(stage, fraction);
  };
}

// A watcher that calls `callback(state)` every `every` steps of the shear
// and after the last; False from it stops the run (its checkpoint written).
run::RunWatcher watcher_of(const py::object& callback, long every, const py::object& progress) {
  run::RunWatcher watcher;
  watcher.quiet = true;  // Python reports through `progress`
  watcher.progress = sink_of(progress);
  watcher.shear_every = every;
  if (!callback.is_none())
    watcher.shear = [callback](const solver::World& w, const solver::ShearTest& t) {
      py::gil_scoped_acquire gil;
      if (callback(state_of(w, &t.state())).is(py::bool_(false))) run::request_stop();
    };
  return watcher;
}

// Calls `work` with the GIL released and Ctrl-C caught: true when it ran
// to its end, false when a callback stopped it; Ctrl-C raises
// KeyboardInterrupt with the run's message (where it stopped, what it kept).
template <typename Work>
bool interruptible(const Work& work) {
  const run::StopSignalScope signals;
  try {
    py::gil_scoped_release released;
    work();
  } catch (const run::Interrupted& e) {
    if (run::stop_signal() == run::kStopRequest) return false;
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    throw py::error_already_set();
  }
  return true;
}

// What resume= and overwrite= ask of a directory that holds a run.
run::Existing existing_of(bool resume, bool overwrite) {
  if (resume && overwrite) throw std::invalid_argument("resume=True and overwrite=True: give one of them");
  return resume ? run::Existing::kResume : overwrite ? run::Existing::kOverwrite : run::Existing::kRefuse;
}

std::string out_of(const std::optional<fs::path>& out) { return out ? out->string() : ""; }

py::object read_json(const fs::path& path) {
  return py::module_::import("json").attr("loads")(solver::read_text_file(must_exist(path)));
}

py::object run(const run::Case& c, const std::optional<fs::path>& out, const py::object& callback, long every,
               bool resume, bool overwrite, const py::object& progress) {
  const run::RunWatcher watcher = watcher_of(callback, every, progress);
  const run::Existing existing = existing_of(resume, overwrite);
  if (!interruptible([&] { run::run_case_result(c, out_of(out), run::MovieRequest{}, watcher, existing); }))
    return py::none();
  return read_json(run::run_directory(c, out_of(out)) / "summary.json");
}

struct Simulation {
  run::SteppedRun run;

  State state() const {
    const solver::World* w = run.world();
    if (!w) throw std::runtime_error("the simulation is fresh: prepare() the specimen first");
    const solver::ShearState* shear = run.test() ? &run.test()->state() : nullptr;
    return state_of(*w, shear, run.case_().name);
  }
  py::object prepare(const py::object& callback, const py::object& progress) {
    run::RunWatcher watcher;
    watcher.quiet = true;
    watcher.progress = sink_of(progress);
    if (!callback.is_none())
      watcher.prepare = [callback](const solver::World& w, const char* stage, double fraction) {
        py::gil_scoped_acquire gil;
        if (callback(state_of(w, nullptr), stage, fraction).is(py::bool_(false))) run::request_stop();
      };
    if (!interruptible([&] { run.prepare(watcher); })) return py::none();
    return py::cast(state());
  }
  State step(long n) {
    interruptible([&] { run.step(n); });
    return state();
  }
  py::object shear(const py::object& callback, long every, const py::object& progress) {
    const run::RunWatcher watcher = watcher_of(callback, every, progress);
    if (!interruptible([&] { run.shear(watcher); })) return py::none();
    return read_json(run.directory() / "summary.json");
  }
  void save(const fs::path& path) const {
    const solver::World* w = run.world();
    if (!w) throw std::runtime_error("the simulation is fresh: nothing to save");
    solver::save_state(path.string(), *w, run.test());
  }
};

py::dict columns_of(const run::SeriesTable& t) {
  py::dict out;
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    out[py::str(t.columns[c])] = py::array_t<double>(t.values[c].size(), t.values[c].data());
  return out;
}

}  // namespace

void define_runs(py::module_& m) {
  m.def("_run", &run, py::arg("case"), py::arg("out"), py::arg("callback"), py::arg("every"), py::arg("resume"),
        py::arg("overwrite"), py::arg("progress"));
  m.def(
      "_read_series",
      [](const fs::path& path) {
        return columns_of(run::read_series_csv(must_exist(fs::is_directory(path) ? path / "series.csv" : path)));
      },
      py::arg("path"));
  m.def(
      "_study_status",
      [](const fs::path& study_file, const fs::path& out) {
        return run::study_manifest(run::load_study(must_exist(study_file)), out).dump();
      },
      py::arg("study_file"), py::arg("out"));
  py::class_<Simulation>(m, "_Simulation")
      .def(py::init([](const run::Case& c, const std::optional<fs::path>& out, bool resume, bool overwrite) {
             return new Simulation{run::SteppedRun(c, out_of(out), existing_of(resume, overwrite))};
           }),
           py::arg("case"), py::arg("out"), py::arg("resume"), py::arg("overwrite"))
      .def_property_readonly("stage",
                             [](const Simulation& s) {
                               static const char* names[] = {"fresh", "prepared", "shearing", "complete"};
                               return names[static_cast<int>(s.run.stage())];
                             })
      .def_property_readonly("directory", [](const Simulation& s) { return s.run.directory(); })
      .def_property_readonly("state", &Simulation::state)
      .def("prepare", &Simulation::prepare, py::arg("callback"), py::arg("progress"))
      .def("step", &Simulation::step, py::arg("n"))
      .def("series",
           [](const Simulation& s) { return columns_of(run::parse_series_csv(s.run.series_text(), "series")); })
      .def("checkpoint", [](const Simulation& s) { s.run.checkpoint(); })
      .def("shear", &Simulation::shear, py::arg("callback"), py::arg("every"), py::arg("progress"))
      .def("save", &Simulation::save, py::arg("path"));
}

}  // namespace ovaldem::python
