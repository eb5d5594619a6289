// SPDX-License-Identifier: MIT
// `ovaldem shear`: constant-volume simple shear of a prepared specimen.

#include <cstdio>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"

namespace ovaldem::cli {

int run_shear(const std::string& case_path, const std::string& from_state, const std::string& out,
              const run::MovieRequest& movie, int threads, run::Existing existing) {
  const run::Case c = run::load_case_with(case_path, threads);
  std::printf("ovaldem shear %s from %s\n", c.name.c_str(), from_state.c_str());
  run::shear_saved(c, from_state, out, movie, existing);
  return 0;
}

Command shear_command() {
  return {"shear", "Constant-volume simple shear of a prepared specimen (monotonic or cyclic)", [](CLI::App& cmd) {
            struct Options {
              std::string case_path, from, out;
              int threads = 0;
              run::Existing existing = run::Existing::kRefuse;
              run::MovieRequest movie;
            };
            auto o = std::make_shared<Options>();
            cmd.add_option("case", o->case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
            cmd.add_option("--from", o->from, "prepared specimen (from ovaldem prepare)")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "output directory (default out/<case name>)");
            options::add_threads_option(cmd, o->threads);
            options::add_existing_run_options(cmd, o->existing, "");
            options::add_movie_request_options(cmd, o->movie);
            return [o] { return run_shear(o->case_path, o->from, o->out, o->movie, o->threads, o->existing); };
          }};
}

}  // namespace ovaldem::cli
