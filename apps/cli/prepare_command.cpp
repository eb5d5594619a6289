// SPDX-License-Identifier: MIT
// `ovaldem prepare`: a case's specimen (free fall, settling, compression)
// into a state file.

#include <cstdio>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::cli {

int run_prepare(const std::string& case_path, const std::string& out_state, int threads) {
  const run::Case c = run::load_case_with(case_path, threads);
  std::printf("ovaldem prepare %s (%d elements, flatness %.2f, sigma_v0 %.4g Pa)\n", c.name.c_str(),
              c.preparation.assembly.count, c.preparation.assembly.flatness, c.preparation.sigma_v0);
  double seconds = 0.0;
  const solver::Specimen s = run::prepare_case(c, seconds);
  solver::save_state(out_state, s.world);
  std::printf("  wrote %s\n", out_state.c_str());
  return 0;
}

Command prepare_command() {
  return {"prepare", "Prepare a case's specimen: free fall, settling, 1D compression to sigma_v0", [](CLI::App& cmd) {
            struct Options {
              std::string case_path, out;
              int threads = 0;
            };
            auto o = std::make_shared<Options>();
            cmd.add_option("case", o->case_path, "case file (TOML), e.g. apps/cases/monotonic-oval.toml")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("-o,--out", o->out, "state file to write")->required();
            options::add_threads_option(cmd, o->threads);
            return [o] { return run_prepare(o->case_path, o->out, o->threads); };
          }};
}

}  // namespace ovaldem::cli
