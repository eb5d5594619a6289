// SPDX-License-Identifier: MIT
#pragma once
// Options several commands share: --threads, the colour quantity and its
// strain window, the colormap, and a run's movie and exports.

#include <CLI/CLI.hpp>

#include <string>

#include "run/run_case.hpp"

namespace ovaldem::options {

// --resume (where `resume` says what it does) and --overwrite, one of
// them, into `existing`; an empty `resume` gives --overwrite alone.
void add_existing_run_options(CLI::App& cmd, run::Existing& existing, const std::string& resume);
// --threads N (1..256) into `n`.
void add_threads_option(CLI::App& cmd, int& n);
// --color-by, one of the quantities of render/figure.hpp, into `quantity`.
void add_color_by_option(CLI::App& cmd, std::string& quantity);
// --window W of dux and drotation; `start` says where its start is found.
CLI::Option* add_window_option(CLI::App& cmd, double& window, const std::string& start);
// --colormap viridis|coolwarm|grey; `help` says the default.
void add_colormap_option(CLI::App& cmd, std::string& colormap, const std::string& help);
// The export formats' keys (export/formats.hpp), for a check.
std::vector<std::string> export_format_keys();
// shear's and run's --movie, --frames, cadence, look and --export options.
void add_movie_request_options(CLI::App& cmd, run::MovieRequest& movie);

}  // namespace ovaldem::options
