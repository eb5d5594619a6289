// SPDX-License-Identifier: MIT
#include "run/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>

#include "run/interval.hpp"
#include "run/point_status.hpp"
#include "run/shared_specimen.hpp"
#include "run/sweep_table.hpp"

namespace ovaldem::run {

namespace {

// How a sweep.csv column reads on an axis or in a legend: the registry's
// label, else (a case key) its name.
std::string axis_name(const std::string& column) {
  if (column == "elements.flatness") return "flatness (short / long axis)";
  if (column == "material.rolling_friction") return "rolling resistance \xce\xbc\xe1\xb5\xa3";
  if (column == "shear.csr") return "cyclic stress ratio \xcf\x84_cyc / \xcf\x83\xe1\xb5\xa5\xe2\x82\x80";
  for (const SweepColumn& c : sweep_columns())
    if (column == c.key && *c.label) return c.label;
  return column;
}

// "shear-zone width, 10-90% [d]" -> the quantity ("shear-zone width"),
// the variant ("10-90%") and the unit ("[d]").
struct AxisName {
  std::string quantity, variant, unit;
};
AxisName split_name(const std::string& column) {
  std::string name = axis_name(column);
  AxisName a;
  if (const std::size_t u = name.rfind(" ["); u != std::string::npos) {
    a.unit = name.substr(u + 1);
    name = name.substr(0, u);
  }
  const std::size_t comma = name.find(", ");
  a.quantity = name.substr(0, comma);
  if (comma != std::string::npos) a.variant = name.substr(comma + 2);
  return a;
}

// Several columns of one quantity share its name on the y axis, and the
// legend names their variants; otherwise the legend names each in full.
bool one_quantity(const std::vector<std::string>& columns) {
  const AxisName first = split_name(columns[0]);
  return std::all_of(columns.begin(), columns.end(), [&](const std::string& c) {
    const AxisName a = split_name(c);
    return a.quantity == first.quantity && a.unit == first.unit && !a.variant.empty();
  });
}
std::string legend_name(const std::string& column, const std::vector<std::string>& columns) {
  return one_quantity(columns) ? split_name(column).variant : axis_name(column);
}
std::string y_axis_name(const std::vector<std::string>& columns) {
  if (columns.size() == 1) return axis_name(columns[0]);
  if (!one_quantity(columns)) return "";
  const AxisName a = split_name(columns[0]);
  return a.quantity + (a.unit.empty() ? "" : " " + a.unit);
}

double number_in(const std::string& field, bool& ok) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  ok = !field.empty() && end && *end == '\0';
  return v;
}

// The rows of one y column and one value of `by` that are done: their
// values by x, and the rows without one at the run-out column's value.
struct CurveRows {
  std::map<double, std::vector<double>> at;              // x -> the rows' values
  std::map<double, std::vector<std::string>> points_at;  // x -> the rows' points
  render::Series runouts;
  std::vector<std::string> runout_points;
  double runout_value = 0.0;
};

// The curves --by asks for: a curve per combination of the values of its
// columns (one, or several comma-separated), named by them ("flatness 1,
// rolling_friction 0.4"); "" for every row without --by.
struct ByColumns {
  std::vector<std::size_t> columns;
  std::vector<std::string> names;  // each column's last dotted part
  std::string group_of(const std::vector<std::string>& row) const {
    std::string g;
    for (std::size_t k = 0; k < columns.size(); ++k) g += (k ? ", " : "") + names[k] + " " + row[columns[k]];
    return g;
  }
};

ByColumns parse_by(const SweepPlotOptions& o, const TextTable& t, const std::string& path) {
  ByColumns by;
  for (std::size_t at = 0; !o.by.empty() && at <= o.by.size();) {
    const std::size_t comma = std::min(o.by.find(',', at), o.by.size());
    const std::string key = o.by.substr(at, comma - at);
    by.columns.push_back(t.index(key, path));
    by.names.push_back(key.substr(key.rfind('.') + 1));
    at = comma + 1;
  }
  return by;
}

// The rows --levels picks: its column and its values, as written.
struct Levels {
  std::size_t column = 0;
  std::vector<std::string> values;
  bool picks(const std::vector<std::string>& row) const {
    return !values.empty() && std::find(values.begin(), values.end(), row[column]) != values.end();
  }
};

Levels parse_levels(const SweepPlotOptions& o, const TextTable& t, const std::string& path) {
  Levels l;
  if (o.levels.empty()) return l;
  const std::size_t eq = o.levels.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == o.levels.size())
    throw std::runtime_error("plot --levels '" + o.levels + "': give KEY=A,B,... (e.g. elements.flatness=0.8,0.5)");
  l.column = t.index(o.levels.substr(0, eq), path);
  std::string rest = o.levels.substr(eq + 1);
  for (std::size_t at = 0; at <= rest.size();) {
    const std::size_t comma = std::min(rest.find(',', at), rest.size());
    l.values.push_back(rest.substr(at, comma - at));
    at = comma + 1;
  }
  return l;
}

CurveRows curve_rows(const SweepPlotOptions& o, const TextTable& t, const std::string& path, std::size_t yi,
                     const ByColumns& by, const std::string& group, const Levels& levels, std::size_t& rows_used) {
  const std::size_t xi = t.index(o.x, path), state = t.index("state", path), point = t.index("point", path);
  CurveRows c;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    if (r[state] != "done" || by.group_of(r) != group || levels.picks(r)) continue;
    bool okx = false, oky = false;
    const double x = number_in(r[xi], okx), y = number_in(r[yi], oky);
    if (!okx)
      throw std::runtime_error(path + ":" + std::to_string(k + 2) + ": " + o.x + " '" + r[xi] + "' is not a number");
    if (!oky) {  // not reached, or not measured for this point
      bool okr = false;
      if (!o.runout.empty()) c.runout_value = number_in(r[t.index(o.runout, path)], okr);
      if (okr) {
        (o.swap ? c.runouts.x : c.runouts.y).push_back(c.runout_value);
        (o.swap ? c.runouts.y : c.runouts.x).push_back(x);
        c.runout_points.push_back(r[point]);
        ++rows_used;
      }
      continue;
    }
    c.at[x].push_back(y);
    c.points_at[x].push_back(r[point]);
    ++rows_used;
  }
  return c;
}

// A curve's mean at each x with its bars (the 95% interval of the mean or
// the range) and its rows as faint dots, in `colour`; appended to `series`,
// and beside each series the points of its dots (none for the mean).
void add_curve(const SweepPlotOptions& o, CurveRows rows, const std::string& column, const std::string& group,
               int colour, std::vector<render::Series>& series, std::vector<std::vector<std::string>>& points) {
  render::Series mean, each;
  std::size_t n_max = 0, n_min = SIZE_MAX;
  for (const auto& [x, ys] : rows.at) {
    const SampleMean sm = sample_mean(ys);
    const double m = sm.mean;
    const bool interval = o.bars == "ci95";
    const double half = interval && ys.size() > 1 ? sm.half_width : 0.0;
    const double lo = interval ? m - half : *std::min_element(ys.begin(), ys.end());
    const double hi = interval ? m + half : *std::max_element(ys.begin(), ys.end());
    // Swapped: the values across (their bars horizontal), the parameter up.
    (o.swap ? mean.y : mean.x).push_back(x);
    (o.swap ? mean.x : mean.y).push_back(m);
    (o.swap ? mean.x_lo : mean.y_lo).push_back(lo);
    (o.swap ? mean.x_hi : mean.y_hi).push_back(hi);
    for (double y : ys) {
      (o.swap ? each.y : each.x).push_back(x);
      (o.swap ? each.x : each.y).push_back(y);
    }
    n_max = std::max(n_max, ys.size());
    n_min = std::min(n_min, ys.size());
  }
  const std::string what = o.y.size() > 1 ? legend_name(column, o.y) : "";
  const std::string& by = group;
  mean.label = what + (what.empty() || by.empty() ? "" : ", ") + by;
  const std::string n = n_min == n_max ? std::to_string(n_max) : std::to_string(n_min) + "-" + std::to_string(n_max);
  const std::string bars = o.bars == "ci95" ? "bars: 95% interval" : "bars: range";
  mean.label += mean.label.empty() ? "mean of " + n + " (" + bars + ")" : " (mean of " + n + "; " + bars + ")";
  mean.dot = 2.0;
  each.line = false;
  each.dot = 1.4;
  each.faint = true;
  mean.colour = each.colour = colour;  // a curve and its samples alike
  if (!rows.at.empty()) {
    series.push_back(std::move(each));  // behind the mean
    points.emplace_back();
    for (auto& [x, names] : rows.points_at) points.back().insert(points.back().end(), names.begin(), names.end());
    series.push_back(std::move(mean));
    points.emplace_back();
  }
  if (!rows.runouts.x.empty()) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", rows.runout_value);
    rows.runouts.label = (by.empty() ? std::string("") : by + ": ") + "none within " + limit + " (" + o.runout + ")";
    rows.runouts.line = false;
    rows.runouts.dot = 2.4;
    rows.runouts.colour = colour;
    series.push_back(std::move(rows.runouts));
    points.push_back(std::move(rows.runout_points));
  }
}

// A level: the done rows of one --levels value, their mean of `column` as
// a line across [lo, hi] of the parameter and its interval (or range) as
// two faint lines, in `colour`; none where no row has a value.
bool add_level(const SweepPlotOptions& o, const TextTable& t, const std::string& path, std::size_t yi,
               const Levels& levels, const std::string& value, const std::string& column, double lo, double hi,
               int colour, std::vector<render::Series>& series, std::vector<std::vector<std::string>>& points,
               std::size_t& rows_used) {
  const std::size_t state = t.index("state", path);
  std::vector<double> ys;
  for (const auto& r : t.rows) {
    bool ok = false;
    const double y = number_in(r[yi], ok);
    if (r[state] == "done" && r[levels.column] == value && ok) ys.push_back(y);
  }
  if (ys.empty()) return false;
  rows_used += ys.size();
  const SampleMean sm = sample_mean(ys);
  const bool interval = o.bars == "ci95";
  const double half = interval && ys.size() > 1 ? sm.half_width : 0.0;
  const double y_lo = interval ? sm.mean - half : *std::min_element(ys.begin(), ys.end());
  const double y_hi = interval ? sm.mean + half : *std::max_element(ys.begin(), ys.end());
  auto line = [&](double y, bool faint) {
    render::Series s;
    (o.swap ? s.y : s.x) = {lo, hi};
    (o.swap ? s.x : s.y) = {y, y};
    s.faint = faint;
    s.colour = colour;
    return s;
  };
  const std::string what = o.y.size() > 1 ? legend_name(column, o.y) + ", " : "";
  const std::string key = t.columns[levels.column];
  render::Series mean = line(sm.mean, false);
  mean.label = what + key.substr(key.rfind('.') + 1) + " " + value + " (mean of " + std::to_string(ys.size()) +
               "; faint: " + (interval ? "95% interval" : "range") + ")";
  series.push_back(line(y_lo, true));
  series.push_back(line(y_hi, true));
  series.push_back(std::move(mean));
  points.insert(points.end(), 3, {});
  return true;
}

// Curves side by side by a hair along the parameter, so that their bars
// (and run-outs) at one value stay apart: on a logarithmic axis by a
// factor (a shift in the value could push a point below zero).
void spread_curves(const SweepPlotOptions& o, std::size_t curves, std::vector<render::Series>& series) {
  if (curves < 2) return;
  const bool log_axis = o.log_x && !o.swap;
  auto along = [&](double v) { return log_axis ? std::log10(v) : v; };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const render::Series& sr : series)
    for (double v : o.swap ? sr.y : sr.x) {
      lo = std::min(lo, along(v));
      hi = std::max(hi, along(v));
    }
  for (render::Series& sr : series)
    for (double& v : o.swap ? sr.y : sr.x) {
      const double shift = 0.008 * (hi - lo) * (static_cast<double>(sr.colour) - 0.5 * (curves - 1));
      v = log_axis ? v * std::pow(10.0, shift) : v + shift;
    }
}

// The parameter's axis hugs its values with a margin, so that points at
// its ends keep their bars off the frame.
render::Axis parameter_axis(const SweepPlotOptions& o, const std::vector<render::Series>& series) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const render::Series& sr : series)
    for (double v : o.swap ? sr.y : sr.x) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const double margin = 0.04 * std::max(hi - lo, 1e-9 + 0.1 * std::abs(lo));
  return {lo - margin, hi + margin, render::tick_step(lo, hi, 9)};
}

}  // namespace

SweepPlot draw_sweep_plot(const TextTable& t, const std::string& path, const SweepPlotOptions& o) {
  if (o.y.empty()) throw std::runtime_error("plot --x: give the columns to plot with --y");
  t.index(o.x, path);
  t.index("state", path);
  const ByColumns by = parse_by(o, t, path);
  const Levels levels = parse_levels(o, t, path);
  SweepPlot out;
  std::vector<render::Series> series;
  std::vector<std::vector<std::string>> points;  // beside each series
  for (const std::string& column : o.y) {
    const std::size_t yi = t.index(column, path);
    std::vector<std::string> groups;  // values of `by`, in order of appearance
    for (const auto& r : t.rows)
      if (!levels.picks(r) && std::find(groups.begin(), groups.end(), by.group_of(r)) == groups.end())
        groups.push_back(by.group_of(r));
    for (const std::string& g : groups) {
      CurveRows rows = curve_rows(o, t, path, yi, by, g, levels, out.rows);
      if (rows.at.empty() && rows.runouts.x.empty()) continue;
      add_curve(o, std::move(rows), column, g, static_cast<int>(out.curves++), series, points);
    }
  }
  if (series.empty()) throw std::runtime_error(path + ": no point that is done has these values");
  spread_curves(o, out.curves, series);
  const render::Axis axis = parameter_axis(o, series);
  // The levels across the parameter's axis, after the curves' colours.
  int colour = static_cast<int>(out.curves);
  std::size_t drawn = 0;
  for (const std::string& column : o.y)
    for (const std::string& value : levels.values)
      drawn += add_level(o, t, path, t.index(column, path), levels, value, column, axis.lo, axis.hi, colour++, series,
                         points, out.rows);
  if (!levels.values.empty() && drawn == 0)
    throw std::runtime_error("plot --levels '" + o.levels + "': no point that is done has these values in " + path);
  render::PlotOptions p;
  p.width = o.width;
  p.height = o.height;
  p.x_label = !o.x_label.empty() ? o.x_label : o.swap ? y_axis_name(o.y) : axis_name(o.x);
  p.y_label = !o.y_label.empty() ? o.y_label : o.swap ? axis_name(o.x) : y_axis_name(o.y);
  out.x_label = p.x_label;
  out.y_label = p.y_label;
  p.title = o.title;
  p.log_x = o.log_x;
  if (o.swap)
    p.y_axis = axis;
  else if (!o.log_x)
    p.x_axis = axis;
  out.plot = render::draw_plot(series, p);
  for (std::size_t s = 0; s < series.size(); ++s)
    for (std::size_t k = 0; k < points[s].size(); ++k) {
      const double x = o.log_x ? std::log10(series[s].x[k]) : series[s].x[k];
      const auto [px, py] = out.plot.pixel(x, series[s].y[k]);
      out.dots.push_back({points[s][k], px, py});
    }
  out.series = std::move(series);
  return out;
}

}  // namespace ovaldem::run
