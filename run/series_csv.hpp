// SPDX-License-Identifier: MIT
#pragma once
// The time series written by `ovaldem run` (series.csv): its rows, written
// as the shear goes and read back for plots and for resuming a run.

#include <string>
#include <vector>

#include "solver/shear_test.hpp"

namespace ovaldem::run {

struct SeriesTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // one vector per column

  // Throws std::runtime_error naming the file and the column when absent.
  const std::vector<double>& column(const std::string& name) const;
};

// Throws std::runtime_error naming the file and line of a malformed row
// (wrong number of fields, a field that is not a number).
SeriesTable read_series_csv(const std::string& path);
// The same from the file's text; `name` names it in errors.
SeriesTable parse_series_csv(const std::string& text, const std::string& name);

// A CSV file of text fields (sweep.csv: names, states and errors beside
// numbers), RFC 4180 quoting. Throws std::runtime_error naming the file
// and line of a row whose field count differs from the header's.
struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // The column's index; throws naming the file and the column when absent.
  std::size_t index(const std::string& column, const std::string& path) const;
};
TextTable read_csv_text(const std::string& path);
// The same from the file's text; `path` names it in errors.
TextTable parse_csv_text(const std::string& text, const std::string& path);

// The columns of series.csv in order, each with what it holds (the
// manual's table; `ovaldem reference series-columns`). The last two, of
// the rolling resistance, are written only by a run whose law resists
// rolling (`rolling`, below: World::resists_rolling): a run without has
// the columns it had before there was one.
struct SeriesColumn {
  std::string name, what;
};
std::vector<SeriesColumn> series_columns();

// The header line of series.csv (with its newline), units in the names.
const std::string& series_header(bool rolling);
// One row (with its newline). Numbers in their shortest exact form, so that
// a row read back is the sample it was written from, bit for bit (a resumed
// run's summary is computed from the rows before the resume point).
std::string series_row(const solver::ShearSample& s, bool rolling);

// What a killed run's series.csv.part holds up to a step: the header and the
// complete rows with step <= last_step, as text and as samples. Stops at the
// first row past last_step or a row cut short. Throws std::runtime_error
// naming the file when it is missing or its header is not
// series_header(rolling).
struct SeriesPrefix {
  std::string text;
  std::vector<solver::ShearSample> samples;
};
SeriesPrefix read_series_prefix(const std::string& path, long last_step, bool rolling);

}  // namespace ovaldem::run
