// SPDX-License-Identifier: MIT
#include "run/state_export.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "export/export_sink.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

std::size_t export_states(const ExportOptions& o) {
  namespace fs = std::filesystem;
  const exports::ExportFormat& format = exports::export_format(o.format);
  std::vector<std::string> files;
  if (fs::is_directory(o.input))
    files = solver::state_files(o.input);
  else if (fs::is_regular_file(o.input))
    files = {o.input};
  else
    throw std::runtime_error("no state file or directory " + o.input);
  solver::require_writable_directory(o.out, "export");
  std::vector<exports::SeriesEntry> series;
  for (const std::string& file : files) {
    const solver::SavedState st = solver::load_state(file);
    const std::string stem = fs::path(file).stem().string();
    const solver::Snapshot s = solver::make_snapshot(st.world, st.shear ? &*st.shear : nullptr, stem);
    format.write(s, o.out, stem);
    series.push_back({stem, s.step, s.time, s.gamma});
  }
  format.finish(o.out, series);
  return files.size();
}

}  // namespace ovaldem::run
