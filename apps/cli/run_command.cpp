// SPDX-License-Identifier: MIT
// `ovaldem run`: a case prepared and sheared, or resumed where it stopped.

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"

namespace ovaldem::cli {

int run_case(const std::string& case_path, const std::string& out, const run::MovieRequest& movie, int threads,
             run::Existing existing) {
  return run_case(run::load_case_with(case_path, threads), out, movie, existing);
}

int run_case(const run::Case& c, const std::string& out, const run::MovieRequest& movie, run::Existing existing) {
  run::run_case_result(c, out, movie, {}, existing);
  return 0;
}

Command run_command() {
  return {"run", "Prepare and shear a case: time series, summary, states", [](CLI::App& cmd) {
            struct Options {
              std::string case_path, out;
              int threads = 0;
              run::Existing existing = run::Existing::kRefuse;
              run::MovieRequest movie;
            };
            auto o = std::make_shared<Options>();
            cmd.add_option("case", o->case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "output directory (default out/<case name>)");
            options::add_threads_option(cmd, o->threads);
            options::add_existing_run_options(
                cmd, o->existing,
                "continue a killed run in the output directory from its newest complete state (a "
                "complete run is left as it is)");
            options::add_movie_request_options(cmd, o->movie);
            return [o] { return run_case(o->case_path, o->out, o->movie, o->threads, o->existing); };
          }};
}

}  // namespace ovaldem::cli
