// SPDX-License-Identifier: MIT
#include "export/export_sink.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "solver/output_file.hpp"

namespace ovaldem::exports {

namespace {
constexpr const char* kIndexHeader = "stem,step,time,gamma\n";
}  // namespace

ExportSink::ExportSink(std::filesystem::path dir, const ExportFormat& format, long resume_step)
    : dir_(std::move(dir)), format_(format) {
  solver::require_writable_directory(dir_.string(), "export");
  if (resume_step < 0) return;
  std::istringstream index(solver::read_text_file(dir_ / "index.csv"));
  std::string line;
  std::getline(index, line);  // the header
  while (std::getline(index, line)) {
    std::istringstream row(line);
    SeriesEntry e;
    char comma = 0;
    if (std::getline(row, e.stem, ',') && row >> e.step >> comma >> e.time >> comma >> e.gamma && e.step < resume_step)
      series_.push_back(e);
  }
}

void ExportSink::consume(const solver::Snapshot& s) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "step_%09ld", s.step);
  if (!series_.empty() && series_.back().stem == stem) return;  // the last state, sampled twice
  format_.write(s, dir_, stem);
  series_.push_back({stem, s.step, s.time, s.gamma});
  std::ostringstream index;
  index.precision(17);
  index << kIndexHeader;
  for (const SeriesEntry& e : series_) index << e.stem << ',' << e.step << ',' << e.time << ',' << e.gamma << '\n';
  solver::write_text_file(dir_ / "index.csv", index.str());
}

void ExportSink::close() { format_.finish(dir_, series_); }

}  // namespace ovaldem::exports
