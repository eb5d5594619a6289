// SPDX-License-Identifier: MIT
// `ovaldem export`: a state, or a directory of them, to VTK, LAMMPS dump
// or CSV files (export/formats.hpp).

#include <cstdio>
#include <filesystem>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/option_tables.hpp"
#include "apps/cli/options.hpp"
#include "export/export_sink.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::app {

std::size_t export_states(const ExportOptions& o) {
  namespace fs = std::filesystem;
  const exports::ExportFormat& format = exports::export_format(o.format);
  std::vector<std::string> files;
  if (fs::is_directory(o.input))
    files = state_files(o.input);
  else if (fs::is_regular_file(o.input))
    files = {o.input};
  else
    throw std::runtime_error("no state file or directory " + o.input);
  require_writable_directory(o.out, "export");
  std::vector<exports::SeriesEntry> series;
  for (const std::string& file : files) {
    const SavedState st = load_state(file);
    const std::string stem = fs::path(file).stem().string();
    const Snapshot s = make_snapshot(st.world, st.shear ? &*st.shear : nullptr, stem);
    format.write(s, o.out, stem);
    series.push_back({stem, s.step, s.time, s.gamma});
  }
  format.finish(o.out, series);
  return files.size();
}

int run_export(const ExportOptions& o) {
  const std::size_t n = export_states(o);
  std::printf("wrote %zu state%s as %s to %s\n", n, n == 1 ? "" : "s", exports::export_format(o.format).key,
              o.out.c_str());
  return 0;
}

void add_export_options(CLI::App& cmd, ExportOptions& o) {
  cmd.add_option("--format", o.format, "vtk, dump or csv")
      ->check(CLI::IsMember(export_format_keys()))
      ->capture_default_str();
}

Command export_command() {
  return {"export", "Write states as VTK (ParaView), LAMMPS dump (OVITO) or CSV files", [](CLI::App& cmd) {
            auto o = std::make_shared<ExportOptions>();
            cmd.add_option("input", o->input, "state file, or a directory of them (e.g. out/CASE/states)")->required();
            cmd.add_option("-o,--out", o->out, "directory to write into (created)")->required();
            add_export_options(cmd, *o);
            return [o] { return run_export(*o); };
          }};
}

}  // namespace ovaldem::app
