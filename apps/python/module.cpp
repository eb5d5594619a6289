// SPDX-License-Identifier: MIT
// `import ovaldem`: states as numpy arrays, series and summaries, cases run
// from a script with a callback, figures and bands. A face over the run
// library, as the command line is: the arrays come from the exporters' one
// registry of fields (export/fields.hpp), so they hold what `ovaldem export
// --format csv` writes; a run is run/run_case.hpp's, so its files are those
// of `ovaldem run`; a figure is render_figure's with the metadata of
// `ovaldem render`; a band is `ovaldem band`'s.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <toml++/toml.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "apps/cli/commands.hpp"
#include "export/fields.hpp"
#include "render/figure.hpp"
#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "run/case_file.hpp"
#include "run/interrupt.hpp"
#include "run/run_case.hpp"
#include "run/series_csv.hpp"
#include "run/stepped_run.hpp"
#include "solver/output_file.hpp"
#include "solver/provenance.hpp"
#include "solver/shear_zone.hpp"
#include "solver/snapshot.hpp"
#include "solver/state_io.hpp"
#include "solver/strain_window.hpp"

namespace py = pybind11;

namespace ovaldem::app {
namespace {

namespace fs = std::filesystem;

// A file or folder a function reads that is not there: Python's
// FileNotFoundError (the translator in PYBIND11_MODULE), naming it. Paths
// arrive as str or any os.PathLike (pybind11/stl/filesystem.h).
struct MissingFile : std::runtime_error {
  explicit MissingFile(const fs::path& p) : std::runtime_error("no such file or folder: " + p.string()) {}
};

std::string must_exist(const fs::path& p) {
  if (!fs::exists(p)) throw MissingFile(p);
  return p.string();
}

// A state: the snapshot the arrays are read from, in id order, and the
// file it came from.
struct State {
  std::string path;  // "" for a state handed to a callback or a Simulation's
  Snapshot snap;
};

State state_of(const World& w, const ShearState* shear, const std::string& title = "") {
  return {"", make_snapshot(w, shear, title)};
}

State load(const fs::path& file) {
  const std::string path = must_exist(file);
  const SavedState saved = load_state(path);
  State s = state_of(saved.world, saved.shear ? &*saved.shear : nullptr, std::filesystem::path(path).stem().string());
  s.path = path;
  return s;
}

py::array_t<double> array_of(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// The columns of a table as `ovaldem export --format csv` names them (the
// geometry first, then each field's components), each a numpy array.
py::dict table(const Snapshot& s, const std::vector<exports::Field>& fields, std::size_t rows,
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
      if (f.kind == exports::FieldKind::Integer) {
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
  const Snapshot& s = st.snap;
  std::vector<double> xi, yi, xj, yj;
  for (const Contact& c : s.network.contacts) {
    xi.push_back(s.x[static_cast<std::size_t>(c.i)]);
    yi.push_back(s.y[static_cast<std::size_t>(c.i)]);
    xj.push_back(c.jx);
    yj.push_back(c.jy);
  }
  return table(s, exports::contact_fields(), s.network.contacts.size(),
               {{"xi", xi}, {"yi", yi}, {"xj", xj}, {"yj", yj}});
}

py::object to_pandas(const py::dict& columns) { return py::module_::import("pandas").attr("DataFrame")(columns); }

// A Python value as a TOML node (a case given as a dict).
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
    throw CaseError("case dict: " + key + ": a number, string, boolean or table, not " +
                        std::string(py::str(py::type::of(v).attr("__name__"))),
                    key, "a number, string, boolean or table");
  }
}

Case case_of_dict(const py::dict& d) {
  toml::table t;
  for (const auto& [k, v] : d) insert_toml(t, py::str(k), v);
  std::ostringstream text;
  text << t << "\n";
  return parse_case(text.str(), "case dict");
}

// A JSON file as Python's json module reads it; what is not JSON is
// refused naming the file.
py::object read_json(const std::string& path) {
  must_exist(path);
  try {
    return py::module_::import("json").attr("loads")(read_text_file(path));
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ValueError)) throw;
    throw std::runtime_error(path + ": " + std::string(py::str(e.value())));
  }
}

// A watcher that calls `callback(state)` every `every` steps of the shear
// and after the last; False from it stops the run (its checkpoint written).
RunWatcher watcher_of(const py::object& callback, long every, bool quiet) {
  RunWatcher watcher;
  watcher.quiet = quiet;
  watcher.shear_every = every;
  if (!callback.is_none())
    watcher.shear = [callback](const World& w, const ShearTest& t) {
      py::gil_scoped_acquire gil;
      if (callback(state_of(w, &t.state())).is(py::bool_(false))) request_stop();
    };
  return watcher;
}

// Calls `work` with the GIL released and Ctrl-C caught: true when it ran
// to its end, false when a callback stopped it; Ctrl-C raises
// KeyboardInterrupt with the run's message (where it stopped, what it kept).
template <typename Work>
bool interruptible(const Work& work) {
  const StopSignalScope signals;
  try {
    py::gil_scoped_release released;
    work();
  } catch (const Interrupted& e) {
    if (stop_signal() == kStopRequest) return false;
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    throw py::error_already_set();
  }
  return true;
}

// Runs a case (see the docstring at the def): the summary, or None when
// the callback stopped it.
// What resume= and overwrite= ask of a directory that holds a run.
Existing existing_of(bool resume, bool overwrite) {
  if (resume && overwrite) throw std::invalid_argument("resume=True and overwrite=True: give one of them");
  return resume ? Existing::Resume : overwrite ? Existing::Overwrite : Existing::Refuse;
}

py::object run(const Case& c, const fs::path& out, const py::object& callback, long every, bool resume,
               bool overwrite, bool quiet) {
  const RunWatcher watcher = watcher_of(callback, every, quiet);
  const Existing existing = existing_of(resume, overwrite);
  if (!interruptible([&] { run_case_result(c, out.string(), MovieRequest{}, watcher, existing); })) return py::none();
  return read_json((run_directory(c, out.string()) / "summary.json").string());
}

// A case run from a script a piece at a time: run/stepped_run.hpp.
struct Simulation {
  SteppedRun run;
  bool quiet;

  State state() const {
    const World* w = run.world();
    if (!w) throw std::runtime_error("the simulation is fresh: prepare() the specimen first");
    const ShearState* shear = run.test() ? &run.test()->state() : nullptr;
    return state_of(*w, shear, run.case_().name);
  }
  py::object prepare(const py::object& callback) {
    RunWatcher watcher;
    watcher.quiet = quiet;
    if (!callback.is_none())
      watcher.prepare = [callback](const World& w, const char* stage, double fraction) {
        py::gil_scoped_acquire gil;
        if (callback(state_of(w, nullptr), stage, fraction).is(py::bool_(false))) request_stop();
      };
    if (!interruptible([&] { run.prepare(watcher); })) return py::none();
    return py::cast(state());
  }
  State step(long n) {
    interruptible([&] { run.step(n); });
    return state();
  }
  py::object shear(const py::object& callback, long every) {
    const RunWatcher watcher = watcher_of(callback, every, quiet);
    if (!interruptible([&] { run.shear(watcher); })) return py::none();
    return read_json((run.directory() / "summary.json").string());
  }
  void save(const fs::path& path) const {
    const World* w = run.world();
    if (!w) throw std::runtime_error("the simulation is fresh: nothing to save");
    save_state(path.string(), *w, run.test());
  }
};

// A figure of a state, as `ovaldem render` draws it with these options.
struct PyFigure {
  render::Figure figure;
  int dpi;
  std::string png() const { return render::encode_png(figure.image, figure.metadata, dpi); }
  py::array_t<std::uint8_t> rgb() const {
    const render::Image& im = figure.image;
    py::array_t<std::uint8_t> a({im.height, im.width, 3});
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        for (int c = 0; c < 3; ++c) a.mutable_at(y, x, c) = im.pixel(x, y)[static_cast<std::size_t>(c)];
    return a;
  }
};

PyFigure render_state(const State& st, const std::string& color_by, int width, const std::string& colormap,
                      bool arrows, bool forces, const std::string& title, int dpi, double window) {
  render::FigureOptions fig;
  fig.width = width;
  fig.quantity = render::parse_quantity(color_by);
  fig.colormap = colormap.empty() ? render::default_colormap(fig.quantity) : colormap;
  fig.arrows = arrows;
  fig.forces = forces;
  fig.dpi = dpi;
  Snapshot snap = st.snap;
  if (!title.empty()) snap.case_name = title;
  if (render::info(fig.quantity).window) {
    if (st.path.empty()) throw std::invalid_argument(color_by + " needs a state loaded from a file (its window's start lies beside it)");
    snap = incremental_of_state(st.path, snap, window);
  }
  render::GlContext gl;
  render::EllipseRenderer renderer(gl);
  return {render::render_figure(renderer, snap, fig), dpi};
}

// The widths `ovaldem band --json` prints, in metres and mean diameters.
py::dict band_of(const State& st, double bin) {
  BandWidth b;
  double d = 0.0;
  if (!st.path.empty()) {
    BandOptions o;
    o.input = st.path;
    o.bin_diameters = bin;
    const BandResult r = measure_band_of(o);
    b = r.width;
    d = r.mean_diameter;
  } else {
    if (!st.snap.has_reference) throw std::runtime_error("the state has no shear reference (no displacements)");
    d = mean_diameter(st.snap);
    b = measure_band(displacement_profile(st.snap, bin * d));
  }
  py::dict j;
  j["mean_diameter_m"] = d;
  j["centre_m"] = b.centre;
  j["jump_m"] = b.jump;
  for (const auto& [key, w] : {std::pair{"fwhm", b.fwhm}, {"w10_90", b.w10_90}, {"erf", b.erf}}) {
    j[py::str(std::string(key) + "_m")] = w;
    j[py::str(std::string(key) + "_d")] = w / d;
  }
  return j;
}

// series.csv of a run directory (or the file): a column per quantity, named
// with its unit as in the CSV.
py::dict columns_of(const SeriesTable& t) {
  py::dict out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) out[py::str(t.columns[c])] = array_of(t.values[c]);
  return out;
}

py::dict read_series(const fs::path& path) {
  return columns_of(read_series_csv(must_exist(fs::is_directory(path) ? path / "series.csv" : path)));
}


py::object read_summary(const fs::path& path) {
  return read_json((fs::is_directory(path) ? path / "summary.json" : path).string());
}

// A study's output folder: its manifest (each point's parameters and state)
// and its table (sweep.csv as columns of text), as `ovaldem sweep --status`
// and `--collect` left them.
py::dict read_study(const fs::path& folder) {
  const std::string dir = must_exist(folder);
  py::dict out;
  out["manifest"] = read_json(dir + "/manifest.json");
  py::dict sweep;
  if (std::filesystem::exists(dir + "/sweep.csv")) {
    const TextTable t = read_csv_text(dir + "/sweep.csv");
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      py::list column;
      for (const auto& row : t.rows) column.append(row[c]);
      sweep[py::str(t.columns[c])] = column;
    }
  }
  out["sweep"] = sweep;
  return out;
}

void define_state(py::module_& m) {
  py::class_<State>(m, "State", "A saved state (or one a run hands its callback): numpy arrays in id order.")
      .def_readonly("path", &State::path, "the file it was loaded from (\"\" in a callback)")
      .def_property_readonly("step", [](const State& s) { return s.snap.step; }, "steps since the world began")
      .def_property_readonly("time", [](const State& s) { return s.snap.time; }, "[s]")
      .def_property_readonly("gamma", [](const State& s) { return s.snap.gamma; }, "shear strain")
      .def_property_readonly("width", [](const State& s) { return s.snap.width; }, "the periodic cell [m]")
      .def_property_readonly("y_bottom", [](const State& s) { return s.snap.y_bottom; }, "bottom plate [m]")
      .def_property_readonly("y_top", [](const State& s) { return s.snap.y_top; }, "top plate [m]")
      .def_property_readonly("sheared", [](const State& s) { return s.snap.has_reference; },
                             "whether displacements count from a shear's start")
      .def("__len__", [](const State& s) { return s.snap.size(); })
      .def("elements", &elements,
           "The elements' table: x, y and every field of `ovaldem export --format csv`, a numpy array each")
      .def("contacts", &contacts, "The contacts' table (pairs, then plates), as the CSV export's")
      .def("elements_frame", [](const State& s) { return to_pandas(elements(s)); }, "elements() as a pandas DataFrame")
      .def("contacts_frame", [](const State& s) { return to_pandas(contacts(s)); }, "contacts() as a pandas DataFrame")
      .def("__repr__", [](const State& s) {
        return "<ovaldem.State " + std::to_string(s.snap.size()) + " elements, gamma " + std::to_string(s.snap.gamma) +
               (s.path.empty() ? "" : ", " + s.path) + ">";
      });
}

void define_figure(py::module_& m) {
  py::class_<PyFigure>(m, "Figure", "A rendered figure: its pixels, PNG bytes and metadata")
      .def_property_readonly("rgb", &PyFigure::rgb, "height x width x 3 uint8")
      .def_property_readonly("png", [](const PyFigure& f) { return py::bytes(f.png()); },
                             "the PNG `ovaldem render` writes, metadata included")
      .def_property_readonly("metadata", [](const PyFigure& f) {
        py::dict d;
        for (const auto& [k, v] : f.figure.metadata) d[py::str(k)] = v;
        return d;
      })
      .def_property_readonly("range", [](const PyFigure& f) { return f.figure.range; }, "the colour range used")
      .def("_repr_png_", [](const PyFigure& f) { return py::bytes(f.png()); })
      .def("save", [](const PyFigure& f, const fs::path& path) {
        render::write_png(path.string(), f.figure.image, f.figure.metadata, f.dpi);
      });
}

void define_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "A case run a piece at a time, in its run directory as `ovaldem run` runs it: prepare(), "
                         "step(n) through the shear, shear() to its end. The files it leaves are those of "
                         "`ovaldem run` of the case, byte for byte.")
      .def(py::init([](const Case& c, const fs::path& out, bool resume, bool overwrite, bool quiet) {
             return new Simulation{SteppedRun(c, out.string(), existing_of(resume, overwrite)), quiet};
           }),
           py::arg("case"), py::arg("out") = "", py::arg("resume") = false, py::arg("overwrite") = false,
           py::arg("quiet") = true,
           "Claims `out` (default out/<case name>) for the case. One that holds a run raises RunExistsError, "
           "unless resume=True (take up where a run of the same case left it) or overwrite=True (replace it)")
      .def_property_readonly("stage", [](const Simulation& s) {
        static const char* names[] = {"fresh", "prepared", "shearing", "complete"};
        return names[static_cast<int>(s.run.stage())];
      }, "fresh, prepared, shearing or complete")
      .def_property_readonly("directory", [](const Simulation& s) { return s.run.directory().string(); })
      .def_property_readonly("state", &Simulation::state, "the state now (the specimen, or the shear's)")
      .def("prepare", &Simulation::prepare, py::arg("callback") = py::none(),
           "Prepares the specimen (writes specimen.state) and returns it. `callback(state, stage, fraction)` "
           "is called every 1000 steps; returning False stops it (nothing is kept; returns None)")
      .def("step", &Simulation::step, py::arg("n") = 1,
           "n steps of the shear (fewer where it ends), sampling the series where `ovaldem run` does; "
           "writes nothing. Returns the state. Ctrl-C raises KeyboardInterrupt between two steps")
      .def("series", [](const Simulation& s) { return columns_of(parse_series_csv(s.run.series_text(), "series")); },
           "the series so far, as read_series gives series.csv")
      .def("checkpoint", [](const Simulation& s) { s.run.checkpoint(); },
           "Writes checkpoint.state and series.csv.part, from which shear(), resume=True or "
           "`ovaldem run --resume` go on")
      .def("shear", &Simulation::shear, py::arg("callback") = py::none(), py::arg("every") = 1000,
           "The rest of the shear with every output of `ovaldem run` (series.csv, summary.json, final.state, "
           "states). callback(state) as for run(). Returns the summary, or None when stopped")
      .def("save", &Simulation::save, py::arg("path"), "Writes the state now to a state file (load_state reads it)");
}

void define_case(py::module_& m) {
  py::class_<Case>(m, "Case", "A case, as a case file (TOML) gives it, checked as `ovaldem run` checks it")
      .def_readonly("name", &Case::name)
      .def_readonly("text", &Case::text, "the case as TOML")
      .def_readwrite("threads", &Case::threads)
      .def_static("from_file", [](const fs::path& path) { return load_case(must_exist(path)); }, py::arg("path"),
                  "Reads a case file")
      .def_static("from_toml", &parse_case, py::arg("text"), py::arg("name") = "case text", "Parses TOML text")
      .def_static("from_dict", &case_of_dict, py::arg("case"), "A dict of the case file's sections and keys");
}

}  // namespace
}  // namespace ovaldem::app

PYBIND11_MODULE(ovaldem, m) {
  using namespace ovaldem::app;
  m.doc() = "ovaldem: 2D distinct element analysis of sand with circular and oval elements";
  m.attr("__version__") = OVALDEM_VERSION;
  m.attr("__commit__") = ovaldem::provenance().commit;  // the build's (solver/provenance.hpp)
  py::register_exception<CaseError>(m, "CaseError", PyExc_ValueError);
  py::register_exception<MissingFile>(m, "MissingFileError", PyExc_FileNotFoundError);
  // A fresh run into a folder that holds one: FileExistsError, with Python's two ways on.
  static py::exception<RunDirectoryTaken> run_exists(m, "RunExistsError", PyExc_FileExistsError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const RunDirectoryTaken& e) {
      run_exists((e.dir.string() + " holds " + e.held + ": resume=True goes on from it, overwrite=True replaces it").c_str());
    }
  });
  define_state(m);
  define_figure(m);
  define_case(m);
  define_simulation(m);
  m.def("load_state", &load, py::arg("path"), "A state file (from run, prepare or shear) as a State");
  m.def("run", &run, py::arg("case"), py::arg("out") = "", py::arg("callback") = py::none(), py::arg("every") = 1000,
        py::arg("resume") = false, py::arg("overwrite") = false, py::arg("quiet") = true,
        "Prepares and shears a case into `out` (default out/<case name>), writing what `ovaldem run` writes. "
        "A folder that holds a run raises RunExistsError, unless resume=True (go on from it; a complete run is "
        "left) or overwrite=True (replace it). "
        "`callback(state)` is called every `every` steps of the shear and after the last; returning False stops "
        "the run with a checkpoint (resume=True goes on). Returns the summary, or None when stopped.");
  m.def("render", &render_state, py::arg("state"), py::arg("color_by") = "ux", py::arg("width") = 1600,
        py::arg("colormap") = "", py::arg("arrows") = false, py::arg("forces") = false, py::arg("title") = "",
        py::arg("dpi") = 300, py::arg("window") = 0.02, "A figure of the state, as `ovaldem render` draws it");
  m.def("band", &band_of, py::arg("state"), py::arg("bin") = 1.0,
        "The shear zone's centre and widths, as `ovaldem band --json` gives them");
  m.def("read_series", &read_series, py::arg("run"), "series.csv of a run directory, a numpy array per column");
  m.def("read_summary", &read_summary, py::arg("run"), "summary.json of a run directory");
  m.def("read_study", &read_study, py::arg("dir"), "A study's manifest and sweep table (out/STUDY)");
}
