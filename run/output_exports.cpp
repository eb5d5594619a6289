// SPDX-License-Identifier: MIT
// States exported as a shear goes (run/shear_output.hpp; export/), on
// their own thread, every --export-every-strain.

#include <algorithm>
#include <cmath>

#include "export/export_sink.hpp"
#include "run/shear_output.hpp"
#include "solver/snapshot_sink.hpp"

namespace ovaldem::run {

std::unique_ptr<ShearOutput> exports_output(const ShearRun& run) {
  const MovieRequest& m = run.movie;
  if (m.export_dir.empty()) return nullptr;
  auto sink = std::make_unique<solver::AsyncSink>(
      std::make_unique<exports::ExportSink>(m.export_dir, exports::export_format(m.export_format),
                                            run.k_start > 0 ? run.world.step_count() : -1),
      4);
  const long every = std::max(1L, std::lround(m.export_every_strain / (run.c.shear.strain_rate * run.c.world.dt)));
  return std::make_unique<SnapshotOutput>(run, std::move(sink), every);
}

}  // namespace ovaldem::run
