// SPDX-License-Identifier: MIT
// The commands Python calls as functions: render, plot, band, export and
// movie. Each takes its options as the command's words (the package turns
// keyword arguments into them), parses them with the command's own table
// (apps/options/option_tables.hpp) and runs what the command runs, so a figure
// is the command's PNG byte for byte and a band its `--json`.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "apps/options/option_tables.hpp"
#include "apps/python/bindings.hpp"
#include "render/png_io.hpp"

namespace ovaldem::python {
namespace {

// A command's options from its words, checked as the command line checks
// them; a refusal is ValueError ("render: --width: Value 50 not in range").
template <typename Options>
Options parse_options(const char* command, void (*add)(CLI::App&, Options&), const std::vector<std::string>& words) {
  Options o;
  CLI::App app{command, command};
  add(app, o);
  std::vector<std::string> reversed(words.rbegin(), words.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string(command) + ": " + e.what());
  }
  return o;
}

Figure render(const State& st, const std::vector<std::string>& words) {
  run::RenderOptions o = parse_options("render", &options::add_render_options, words);
  o.state = st.path.value_or("");
  const render::Figure f = run::render_figure_of(o, st.snap);
  return {f.image, f.metadata, o.dpi, f.range};
}

Figure plot(const std::vector<fs::path>& inputs, const std::vector<std::string>& words) {
  run::PlotCommandOptions o = parse_options("plot", &options::add_plot_options, words);
  for (const fs::path& p : inputs) o.inputs.push_back(must_exist(p));
  run::PlotFigure f = run::plot_figure_of(o);
  return {std::move(f.image), std::move(f.metadata), 300, std::nullopt};
}

std::string band_of_path(const fs::path& input, const std::vector<std::string>& words) {
  run::BandOptions o = parse_options("band", &options::add_band_options, words);
  o.input = must_exist(input);
  return run::band_json(o);
}

std::string band_of_state(const State& st, const std::vector<std::string>& words) {
  run::BandOptions o = parse_options("band", &options::add_band_options, words);
  o.input = st.path.value_or("");
  return run::band_json(o, st.snap);
}

std::size_t export_states(const fs::path& input, const fs::path& out, const std::vector<std::string>& words) {
  run::ExportOptions o = parse_options("export", &options::add_export_options, words);
  o.input = must_exist(input);
  o.out = out.string();
  return run::export_states(o);
}

long movie(const fs::path& states, const std::optional<fs::path>& out, const std::optional<fs::path>& frames,
           const std::vector<std::string>& words) {
  run::MovieCommandOptions o = parse_options("movie", &options::add_movie_options, words);
  o.states_dir = must_exist(states);
  if (out) o.out = out->string();
  if (frames) o.frames_dir = frames->string();
  py::gil_scoped_release released;  // minutes for a long run; nothing Python is touched
  return run::make_movie(o);
}

py::array_t<std::uint8_t> rgb(const Figure& f) {
  const render::Image& im = f.image;
  py::array_t<std::uint8_t> a({im.height, im.width, 3});
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int c = 0; c < 3; ++c) a.mutable_at(y, x, c) = im.pixel(x, y)[static_cast<std::size_t>(c)];
  return a;
}

}  // namespace

void define_figures(py::module_& m) {
  py::class_<Figure>(m, "Figure", "A rendered figure or plot: its pixels, its PNG and the PNG's metadata.")
      .def_property_readonly("rgb", &rgb, "The pixels, a height x width x 3 uint8 numpy array.")
      .def_property_readonly(
          "png", [](const Figure& f) { return py::bytes(f.png()); },
          "The PNG file the command writes, metadata included, as bytes.")
      .def_property_readonly(
          "metadata",
          [](const Figure& f) {
            py::dict d;
            for (const auto& [k, v] : f.metadata) d[py::str(k)] = v;
            return d;
          },
          "The PNG's text chunks (Quantity, Gamma, RangeLow, RangeHigh, ...), a dict of str.")
      .def_readonly("range", &Figure::range, "The colour range a render used, in the quantity's unit; None for a plot.")
      .def_readonly("dpi", &Figure::dpi, "The resolution written to the PNG.")
      .def("_repr_png_", [](const Figure& f) { return py::bytes(f.png()); })
      .def(
          "save",
          [](const Figure& f, const fs::path& path) { render::write_png(path.string(), f.image, f.metadata, f.dpi); },
          py::arg("path"), "Writes the PNG (through a .part file, as the command does).");
  m.def("_render", &render, py::arg("state"), py::arg("words"));
  m.def("_plot", &plot, py::arg("inputs"), py::arg("words"));
  m.def("_band", &band_of_path, py::arg("input"), py::arg("words"));
  m.def("_band", &band_of_state, py::arg("state"), py::arg("words"));
  m.def("_export", &export_states, py::arg("input"), py::arg("out"), py::arg("words"));
  m.def("_movie", &movie, py::arg("states"), py::arg("out"), py::arg("frames"), py::arg("words"));
}

}  // namespace ovaldem::python
