// SPDX-License-Identifier: MIT
// The series of a shear (run/shear_output.hpp): a row per sample.

#include <stdexcept>

#include "run/shear_output.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::run {

namespace fs = std::filesystem;

SeriesOutput::SeriesOutput(const ShearRun& run, SeriesPrefix before)
    : run_(run), samples_(std::move(before.samples)), temp_(run.dir / "series.csv.part") {
  if (run.k_start > 0) {
    const long every = run.c.output.sample_every;
    const long rows = (run.k_start + every - 1) / every;
    if (static_cast<long>(samples_.size()) != rows)
      throw std::runtime_error(temp_.string() + " holds " + std::to_string(samples_.size()) +
                               " rows before the state at shear step " + std::to_string(run.k_start) +
                               ", which needs " + std::to_string(rows) + ": cannot resume without a gap");
  }
  csv_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!csv_) throw std::runtime_error(solver::write_error(temp_.string()));
  csv_ << (run.k_start > 0 ? before.text : series_header(run.world.resists_rolling()));
}

void SeriesOutput::after_step(long, bool measured) {
  if (!measured) return;
  samples_.push_back(run_.test.sample());
  csv_ << series_row(samples_.back(), run_.world.resists_rolling());
}

void SeriesOutput::flush() {
  csv_.flush();
  if (!csv_) throw std::runtime_error(solver::write_error(temp_.string()));
}

void SeriesOutput::commit() {
  const fs::path final_path = run_.dir / "series.csv";
  csv_.close();
  if (!csv_) throw std::runtime_error(solver::write_error(final_path.string()));
  fs::rename(temp_, final_path);
}

ResumableSaver::ResumableSaver(const ShearRun& run, SeriesOutput& series, WallTime& wall, double shear_before)
    : run_(run), series_(series), wall_(wall), shear_before_(shear_before), start_(std::chrono::steady_clock::now()) {}

double ResumableSaver::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ResumableSaver::save(const fs::path& path) {
  series_.flush();
  solver::save_state(path.string(), run_.world, &run_.test);
  wall_.shear_s = shear_before_ + seconds();
  write_wall_time(run_.dir, wall_);
}

}  // namespace ovaldem::run
