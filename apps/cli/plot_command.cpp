// SPDX-License-Identifier: MIT
// `ovaldem plot`: stress-strain and stress-path figures from series.csv
// files (paper Figs. 5, 8-11), several series on one figure; and a study's
// results from its sweep.csv, mean and spread over the seeds.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/option_tables.hpp"
#include "apps/cli/options.hpp"
#include "render/plot.hpp"
#include "render/png_io.hpp"
#include "run/series_csv.hpp"
#include "run/sweep_plot.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::app {

namespace {

// sweep.csv: the figure of run/sweep_plot.hpp.
PlotFigure plot_sweep(const PlotCommandOptions& o) {
  if (o.inputs.size() != 1) throw std::invalid_argument("plot --x: give one sweep.csv");
  const std::string& path = o.inputs[0];
  SweepPlot sweep = draw_sweep_plot(read_csv_text(path), path,
                                    {o.x, o.y, o.by, o.bars, o.swap, o.log_x, o.runout, o.width, o.height, o.title});
  return {std::move(sweep.plot.image),
          {{"Software", software_name()}, {"Plot", "sweep"}, {"Source", path}},
          std::to_string(sweep.curves) + " curves from " + std::to_string(sweep.rows) + " rows"};
}

}  // namespace

int run_plot(const PlotCommandOptions& o) {
  const PlotFigure plot = plot_figure_of(o);
  render::write_png(o.out, plot.image, plot.metadata);
  std::printf("wrote %s (%d x %d px, %s)\n", o.out.c_str(), plot.image.width, plot.image.height, plot.drew.c_str());
  return 0;
}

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
          {{"Software", software_name()}, {"Plot", o.kind}, {"Units", o.units}},
          std::to_string(series.size()) + " series"};
}

void add_plot_options(CLI::App& cmd, PlotCommandOptions& o) {
  cmd.add_option("--kind", o.kind, "stress-strain (tau vs gamma) or stress-path (tau vs sigma_v)")
      ->check(CLI::IsMember({"stress-strain", "stress-path"}))
      ->capture_default_str();
  cmd.add_option("--units", o.units, "kPa or kgf/cm2")->check(CLI::IsMember({"kPa", "kgf/cm2"}))->capture_default_str();
  cmd.add_option("--labels", o.labels, "legend labels (default: the CSVs' directory names)")->delimiter(',');
  cmd.add_option("--title", o.title, "title");
  cmd.add_option("--width", o.width, "width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  cmd.add_option("--height", o.height, "height [px]")->check(CLI::Range(200, 16384))->capture_default_str();
  auto* x = cmd.add_option("--x", o.x, "sweep.csv: the parameter on the x axis (e.g. elements.flatness)");
  cmd.add_option("--bars", o.bars,
                 "sweep.csv: bars of the 95% confidence interval of the mean (ci95) or of the rows' range")
      ->check(CLI::IsMember({"ci95", "range"}))
      ->capture_default_str();
  cmd.add_option("--y", o.y, "sweep.csv: the columns to plot (e.g. peak_friction_deg or band_10_90_d,band_erf_d)")
      ->delimiter(',')
      ->needs(x);
  cmd.add_option("--by", o.by, "sweep.csv: a curve per value of this parameter")->needs(x);
  cmd.add_flag("--swap", o.swap, "sweep.csv: the values across, the --x parameter up (e.g. CSR against N_L)")->needs(x);
  cmd.add_flag("--log-x", o.log_x, "sweep.csv: a logarithmic horizontal axis")->needs(x);
  cmd.add_option("--runout", o.runout,
                 "sweep.csv: rows without a value drawn at this column's (e.g. max_cycles: not liquefied)")
      ->needs(x);
}

Command plot_command() {
  return {"plot", "Stress-strain or stress-path figure from series.csv files", [](CLI::App& cmd) {
            auto o = std::make_shared<PlotCommandOptions>();
            cmd.add_option("series", o->inputs, "series.csv files (from ovaldem run), or one sweep.csv with --x")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "PNG to write")->required();
            add_plot_options(cmd, *o);
            return [o] { return run_plot(*o); };
          }};
}

}  // namespace ovaldem::app
