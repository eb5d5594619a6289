// SPDX-License-Identifier: MIT
#pragma once
// A subcommand of `ovaldem`: its name, its one-line help, the options it
// adds to the command line, and what it runs once they are parsed. main.cpp
// is a loop over the table (apps/cli/command_table.cpp); a command is one
// file that defines its entry (as LAMMPS registers a style in one file).

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ovaldem::cli {

struct Command {
  const char* name;
  const char* help;
  // Adds the command's options to `cmd` (the values live in what the
  // returned function holds) and returns what runs when it was chosen.
  std::function<std::function<int()>(CLI::App& cmd)> define;
  // Runs stop cleanly on SIGTERM (Slurm) and Ctrl-C; the viewer keeps its own.
  bool catches_stop_signals = true;
};

// Every command, in the order --help lists them.
const std::vector<Command>& command_table();

// Each command's entry (defined in its own file under apps/cli).
Command demo_command();
Command prepare_command();
Command shear_command();
Command run_command();
Command render_command();
Command movie_command();
Command export_command();
Command band_command();
Command plot_command();
Command paper_command();
Command sweep_command();
Command point_command();
Command view_command();
Command reference_command();
Command completion_command();

}  // namespace ovaldem::cli
