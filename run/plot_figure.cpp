// SPDX-License-Identifier: MIT
#include "run/plot_figure.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "render/plot.hpp"
#include "run/series_csv.hpp"
#include "run/sweep_plot.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::run {

namespace {

// sweep.csv: the figure of run/sweep_plot.hpp.
PlotFigure plot_sweep(const PlotCommandOptions& o) {
  if (o.inputs.size() != 1) throw std::invalid_argument("plot --x: give one sweep.csv");
  const std::string& path = o.inputs[0];
  SweepPlot sweep = draw_sweep_plot(
      read_csv_text(path), path,
      {o.x, o.y, o.by, o.bars, o.swap, o.log_x, o.runout, o.levels, o.width, o.height, o.title, o.x_label, o.y_label});
  return {std::move(sweep.plot.image),
          {{"Software", solver::software_name()}, {"Plot", "sweep"}, {"Source", path}},
          std::to_string(sweep.curves) + " curves from " + std::to_string(sweep.rows) + " rows"};
}

}  // namespace

PlotFigure plot_figure_of(const PlotCommandOptions& o) {
  if (!o.x.empty()) return plot_sweep(o);
  const bool path_plot = o.kind == "stress-path";
  const double unit = o.units == "kgf/cm2" ? 98066.5 : 1e3;  // Pa per shown unit
  const std::string u = o.units == "kgf/cm2" ? "kgf/cm\xc2\xb2" : "kPa";
  std::vector<render::Series> series;
  render::PlotOptions p;
  p.width = o.width;
  p.height = o.height;
  p.x_label = path_plot ? "vertical stress \xcf\x83\xe1\xb5\xa5 [" + u + "]" : "shear strain \xce\xb3 [%]";
  p.y_label = "shear stress \xcf\x84 [" + u + "]";
  for (std::size_t k = 0; k < o.inputs.size(); ++k) {
    const SeriesTable t = read_series_csv(o.inputs[k]);
    const std::vector<double>& tau = t.column("tau_Pa");
    const std::vector<double>& x = path_plot ? t.column("sigma_v_top_Pa") : t.column("gamma");
    const std::vector<double>& cycle = t.column("cycle");
    render::Series s;
    s.label = k < o.labels.size() ? o.labels[k] : std::filesystem::path(o.inputs[k]).parent_path().filename().string();
    for (std::size_t i = 0; i < tau.size(); ++i) {
      s.x.push_back(path_plot ? x[i] / unit : 100.0 * x[i]);
      s.y.push_back(tau[i] / unit);
    }
    // Cyclic runs: the peak of each cycle lettered A, B, C, ... (paper Figs. 8-11).
    const int cycles = cycle.empty() ? 0 : static_cast<int>(*std::max_element(cycle.begin(), cycle.end())) + 1;
    if (cycles > 1)
      for (int c = 0; c < cycles && c < 26; ++c) {
        std::size_t best = 0;
        bool found = false;
        for (std::size_t i = 0; i < tau.size(); ++i)
          if (static_cast<int>(cycle[i]) == c && (!found || tau[i] > tau[best])) {
            best = i;
            found = true;
          }
        if (found) p.markers.push_back({s.x[best], s.y[best], std::string(1, static_cast<char>('A' + c)), k});
      }
    series.push_back(std::move(s));
  }
  p.title = o.title.empty() ? (path_plot ? "stress path" : "stress-strain") : o.title;
  render::Plot plot = render::draw_plot(series, p);
  return {std::move(plot.image),
          {{"Software", solver::software_name()}, {"Plot", o.kind}, {"Units", o.units}},
          std::to_string(series.size()) + " series"};
}

}  // namespace ovaldem::run
