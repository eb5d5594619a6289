// SPDX-License-Identifier: MIT
#pragma once
// Stress-strain and stress-path figures of series.csv files (paper Figs.
// 5, 8-11), and a study's results from its sweep.csv, as `ovaldem plot`
// and Python's plot() draw them.

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/png_io.hpp"

namespace ovaldem::run {

struct PlotCommandOptions {
  std::vector<std::string> inputs, labels;
  std::string kind = "stress-strain", units = "kPa", out, title;
  int width = 1200, height = 900;
  // A study's sweep.csv: a parameter column against value columns, the mean
  // and spread of the rows (seeds) at each x, a curve per value of `by`.
  std::string x, by;
  std::vector<std::string> y;
  bool swap = false;   // the values on the horizontal axis, the parameter up (CSR against N_L)
  bool log_x = false;  // a logarithmic horizontal axis
  // Rows done without a value (a run that did not liquefy) drawn at this
  // column's value instead, as run-outs (e.g. max_cycles).
  std::string runout;
  // KEY=A,B,...: the rows with these values of KEY drawn as horizontal
  // levels (their mean and its interval) across the figure, not as curves.
  std::string levels;
  // The bars at each x: "ci95", the 95% confidence interval of the mean
  // (Student's t, run/interval.hpp; none for one row), or "range".
  std::string bars = "ci95";
  std::string x_label, y_label;  // the axes' names ("": the columns')
};
// The figure run_plot writes, its metadata, and what it drew ("3 series").
struct PlotFigure {
  render::Image image;
  render::Metadata metadata;
  std::string drew;
};
PlotFigure plot_figure_of(const PlotCommandOptions& options);

}  // namespace ovaldem::run
