// SPDX-License-Identifier: MIT
#pragma once
// A study's table: sweep.csv and sweep.md (a row per point, its parameters,
// state and summary), its columns, and the comparison of the points at two
// values of a parameter (`ovaldem sweep --compare`).

#include <filesystem>
#include <string>
#include <vector>

#include "run/study_file.hpp"

namespace ovaldem::run {

// The values sweep.csv holds after a point's parameters and state, in
// their order, and how figures label them: the one list that the table,
// its markdown and `ovaldem plot sweep.csv` read. Per-cycle columns
// (cycleK_peak_tau_Pa, cycleK_min_tau_Pa, cycleK_sigma_v_end_Pa) stand
// where the entry "cycles" does.
struct SweepColumn {
  const char* key;    // the summary.json key (wall_s: the sum of the two wall times)
  const char* label;  // "quantity, variant [unit]" on a figure's axis
  bool in_markdown;   // shown in sweep.md's tables
};
const std::vector<SweepColumn>& sweep_columns();

// out/sweep.csv and out/sweep.md: a row per point, its parameters and
// its summary (run/run_case.cpp's summary.json). Returns how many are done.
int collect_sweep(const Study& study, const std::filesystem::path& out);
// What collect_sweep writes to sweep.csv, as text, writing nothing (the
// viewer's table and plots are read from this, as `ovaldem plot` reads the file).
std::string sweep_csv_text(const Study& study, const std::filesystem::path& out);

// `ovaldem sweep STUDY --compare KEY=A,B`: for every value column, the
// difference of the means over the seeds between the done points with KEY
// at A and at B, with its 95% confidence interval (Welch), as a table on
// stdout; once for each combination of the study's other axes (the seed
// aside). Throws std::runtime_error naming the study when KEY is no axis,
// a value is none of its values or no combination has done points at both.
void compare_sweep(const Study& study, const std::filesystem::path& out, const std::string& spec);

}  // namespace ovaldem::run
