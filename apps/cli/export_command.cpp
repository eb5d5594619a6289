// SPDX-License-Identifier: MIT
// `ovaldem export`: a state, or a directory of them, to VTK, LAMMPS dump
// or CSV files (export/formats.hpp).

#include <cstdio>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/option_tables.hpp"
#include "export/export_sink.hpp"

namespace ovaldem::cli {

int run_export(const run::ExportOptions& o) {
  const std::size_t n = run::export_states(o);
  std::printf("wrote %zu state%s as %s to %s\n", n, n == 1 ? "" : "s", exports::export_format(o.format).key,
              o.out.c_str());
  return 0;
}

Command export_command() {
  return {"export", "Write states as VTK (ParaView), LAMMPS dump (OVITO) or CSV files", [](CLI::App& cmd) {
            auto o = std::make_shared<run::ExportOptions>();
            cmd.add_option("input", o->input, "state file, or a directory of them (e.g. out/CASE/states)")->required();
            cmd.add_option("-o,--out", o->out, "directory to write into (created)")->required();
            options::add_export_options(cmd, *o);
            return [o] { return run_export(*o); };
          }};
}

}  // namespace ovaldem::cli
