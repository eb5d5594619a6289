#pragma once
// The time series written by `ovaldem run` (series.csv), read back for plots.

#include <string>
#include <vector>

namespace ovaldem::app {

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

}  // namespace ovaldem::app
