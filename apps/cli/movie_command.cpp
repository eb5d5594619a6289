// SPDX-License-Identifier: MIT
// `ovaldem movie`: re-render a movie (and/or PNG frames) from saved states.

#include <cstdio>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/option_tables.hpp"

namespace ovaldem::cli {

int run_movie(const run::MovieCommandOptions& o) {
  const long frames = run::make_movie(o);
  std::printf("wrote %s%s%s (%ld frames from %s)\n", o.out.c_str(),
              o.out.empty() || o.frames_dir.empty() ? "" : " and ",
              o.frames_dir.empty() ? "" : (o.frames_dir + "/frame_*.png").c_str(), frames, o.states_dir.c_str());
  return 0;
}

Command movie_command() {
  return {
      "movie", "Re-render a movie from saved states (e.g. out/CASE/states)", [](CLI::App& cmd) {
        auto o = std::make_shared<run::MovieCommandOptions>();
        cmd.add_option("states", o->states_dir, "directory of state files")->required()->check(CLI::ExistingDirectory);
        cmd.add_option("-o,--out", o->out, "MP4 to write");
        cmd.add_option("--frames", o->frames_dir, "also write the frames as PNGs into DIR");
        options::add_movie_options(cmd, *o);
        return [o] { return run_movie(*o); };
      }};
}

}  // namespace ovaldem::cli
