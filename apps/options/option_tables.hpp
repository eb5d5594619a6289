// SPDX-License-Identifier: MIT
#pragma once
// The options of the commands Python offers as functions (render, band,
// export, movie, plot), past their inputs and outputs, into the run
// library's requests: each command's file (apps/cli) adds them to its
// command line, and the Python module (apps/python) parses its keyword
// arguments with the same table, so both check a value alike and fill the
// same request.

#include <CLI/CLI.hpp>

#include "run/band_measurement.hpp"
#include "run/plot_figure.hpp"
#include "run/state_export.hpp"
#include "run/state_figure.hpp"
#include "run/state_movie.hpp"

namespace ovaldem::options {

void add_render_options(CLI::App& cmd, run::RenderOptions& o);
void add_band_options(CLI::App& cmd, run::BandOptions& o);
void add_export_options(CLI::App& cmd, run::ExportOptions& o);
void add_movie_options(CLI::App& cmd, run::MovieCommandOptions& o);
void add_plot_options(CLI::App& cmd, run::PlotCommandOptions& o);

}  // namespace ovaldem::options
