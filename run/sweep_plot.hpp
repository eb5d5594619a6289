// SPDX-License-Identifier: MIT
#pragma once
// A study's results as a figure, from its sweep.csv (run/sweep_table.hpp):
// for each value column (and each value of a `by` parameter) the points
// that are done, grouped by the x parameter: their mean (a line), the 95%
// confidence interval of the mean or their range (bars) and each point (a
// faint dot); points done without a value drawn as run-outs at another
// column's value; rows picked by `levels` drawn as horizontal levels
// instead (their mean as a line across the figure, its interval as two
// faint ones: a reference such as the ovals beside disks against mu_r).
// `ovaldem plot sweep.csv --x ...` and the viewer's study page draw with
// this one function.

#include <string>
#include <vector>

#include "render/plot.hpp"
#include "run/series_csv.hpp"

namespace ovaldem::run {

struct SweepPlotOptions {
  std::string x;               // the parameter column (e.g. elements.flatness)
  std::vector<std::string> y;  // the value columns
  std::string by;              // a curve per value of this column, or of several (comma-separated) ("" none)
  std::string bars = "ci95";   // "ci95": the 95% interval of the mean (Student's t); "range"
  bool swap = false;           // the values across, the parameter up (CSR against N_L)
  bool log_x = false;          // a logarithmic horizontal axis
  std::string runout;          // rows done without a value drawn at this column's value
  std::string levels;          // KEY=A,B,...: these rows as horizontal levels across the figure ("" none)
  int width = 1200, height = 900;
  std::string title;
  std::string x_label, y_label;  // the axes' names ("": the columns' labels, as axis_name gives them)
};

// Where a point's dot landed on the figure [px], so that a click finds it.
struct SweepDot {
  std::string point;  // the row's `point` column
  double x, y;
};

struct SweepPlot {
  render::Plot plot;
  std::size_t curves = 0, rows = 0;  // curves drawn, rows they use
  std::string x_label, y_label;      // the axes' names as drawn
  std::vector<SweepDot> dots;        // a dot per row used
  // What was drawn: each curve's rows as dots, then its means with their
  // bars (y_lo, y_hi; x_lo, x_hi swapped), then its run-outs.
  std::vector<render::Series> series;
};

// Throws std::runtime_error naming `source` (the table's file) for a column
// it lacks, a parameter that is not a number, or no point done with these
// values, and naming --levels where it is not KEY=A,B,... of a column with
// such rows; std::invalid_argument for a size outside 200..16384.
SweepPlot draw_sweep_plot(const TextTable& table, const std::string& source, const SweepPlotOptions& options);

}  // namespace ovaldem::run
