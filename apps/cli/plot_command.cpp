// SPDX-License-Identifier: MIT
// `ovaldem plot`: stress-strain and stress-path figures from series.csv
// files (paper Figs. 5, 8-11), several series on one figure; and a study's
// results from its sweep.csv, mean and spread over the seeds.

#include <cstdio>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/option_tables.hpp"
#include "render/png_io.hpp"

namespace ovaldem::cli {

int run_plot(const run::PlotCommandOptions& o) {
  const run::PlotFigure plot = run::plot_figure_of(o);
  render::write_png(o.out, plot.image, plot.metadata);
  std::printf("wrote %s (%d x %d px, %s)\n", o.out.c_str(), plot.image.width, plot.image.height, plot.drew.c_str());
  return 0;
}

Command plot_command() {
  return {"plot", "Stress-strain or stress-path figure from series.csv files", [](CLI::App& cmd) {
            auto o = std::make_shared<run::PlotCommandOptions>();
            cmd.add_option("series", o->inputs, "series.csv files (from ovaldem run), or one sweep.csv with --x")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "PNG to write")->required();
            options::add_plot_options(cmd, *o);
            return [o] { return run_plot(*o); };
          }};
}

}  // namespace ovaldem::cli
