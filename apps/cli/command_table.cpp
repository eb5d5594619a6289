// SPDX-License-Identifier: MIT
#include "apps/cli/command.hpp"

namespace ovaldem::cli {

const std::vector<Command>& command_table() {
  static const std::vector<Command> table = {
      demo_command(),  prepare_command(), shear_command(), run_command(),       render_command(),
      movie_command(), export_command(),  band_command(),  plot_command(),      paper_command(),
      sweep_command(), point_command(),   view_command(),  reference_command(), completion_command(),
  };
  return table;
}

}  // namespace ovaldem::cli
