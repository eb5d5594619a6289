// `ovaldem plot`: stress-strain and stress-path figures from series.csv
// files (paper Figs. 5, 8-11), several series on one figure; and a study's
// results from its sweep.csv, mean and spread over the seeds.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/options.hpp"
#include "run/interval.hpp"
#include "run/series_csv.hpp"
#include "run/sweep_points.hpp"
#include "render/plot.hpp"
#include "render/png_io.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::app {

namespace {

// How a sweep.csv column reads on an axis or in a legend: the registry's
// label, else (a case key) its name.
std::string axis_name(const std::string& column) {
  if (column == "elements.flatness") return "flatness (short / long axis)";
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
  std::map<double, std::vector<double>> at;  // x -> the rows' values
  render::Series runouts;
  double runout_value = 0.0;
};

CurveRows curve_rows(const PlotCommandOptions& o, const TextTable& t, const std::string& path, std::size_t yi,
                     const std::string& group, std::size_t& rows_used) {
  const std::size_t xi = t.index(o.x, path), state = t.index("state", path);
  const std::size_t byi = o.by.empty() ? 0 : t.index(o.by, path);
  CurveRows c;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    if (r[state] != "done" || (!o.by.empty() && r[byi] != group)) continue;
    bool okx = false, oky = false;
    const double x = number_in(r[xi], okx), y = number_in(r[yi], oky);
    if (!okx) throw std::runtime_error(path + ":" + std::to_string(k + 2) + ": " + o.x + " '" + r[xi] + "' is not a number");
    if (!oky) {  // not reached, or not measured for this point
      bool okr = false;
      if (!o.runout.empty()) c.runout_value = number_in(r[t.index(o.runout, path)], okr);
      if (okr) {
        (o.swap ? c.runouts.x : c.runouts.y).push_back(c.runout_value);
        (o.swap ? c.runouts.y : c.runouts.x).push_back(x);
        ++rows_used;
      }
      continue;
    }
    c.at[x].push_back(y);
    ++rows_used;
  }
  return c;
}

// A curve's mean at each x with its bars (the 95% interval of the mean or
// the range) and its rows as faint dots, in `colour`; appended to `series`.
void add_curve(const PlotCommandOptions& o, CurveRows rows, const std::string& column, const std::string& group,
               int colour, std::vector<render::Series>& series) {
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
  const std::string by = o.by.empty() ? "" : o.by.substr(o.by.rfind('.') + 1) + " " + group;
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
    series.push_back(std::move(mean));
  }
  if (!rows.runouts.x.empty()) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", rows.runout_value);
    rows.runouts.label = (by.empty() ? std::string("") : by + ": ") + "none within " + limit + " (" + o.runout + ")";
    rows.runouts.line = false;
    rows.runouts.dot = 2.4;
    rows.runouts.colour = colour;
    series.push_back(std::move(rows.runouts));
  }
}

// Curves side by side by a hair along the parameter, so that their bars
// (and run-outs) at one value stay apart: on a logarithmic axis by a
// factor (a shift in the value could push a point below zero).
void spread_curves(const PlotCommandOptions& o, std::size_t curves, std::vector<render::Series>& series) {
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
render::Axis parameter_axis(const PlotCommandOptions& o, const std::vector<render::Series>& series) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const render::Series& sr : series)
    for (double v : o.swap ? sr.y : sr.x) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const double margin = 0.04 * std::max(hi - lo, 1e-9 + 0.1 * std::abs(lo));
  return {lo - margin, hi + margin, render::tick_step(lo, hi, 9)};
}

// sweep.csv: for each y column (and each value of `by`), the rows that are
// done grouped by x: their mean (a line), the 95% confidence interval of
// the mean or their range (bars) and each of them (faint dots).
int plot_sweep(const PlotCommandOptions& o) {
  if (o.inputs.size() != 1) throw std::runtime_error("plot --x: give one sweep.csv");
  if (o.y.empty()) throw std::runtime_error("plot --x: give the columns to plot with --y");
  const std::string& path = o.inputs[0];
  const TextTable t = read_csv_text(path);
  t.index(o.x, path);
  t.index("state", path);
  const std::size_t byi = o.by.empty() ? 0 : t.index(o.by, path);
  std::vector<render::Series> series;
  std::size_t rows_used = 0, curves_drawn = 0;
  for (const std::string& column : o.y) {
    const std::size_t yi = t.index(column, path);
    std::vector<std::string> groups;  // values of `by`, in order of appearance
    for (const auto& r : t.rows)
      if (std::find(groups.begin(), groups.end(), o.by.empty() ? "" : r[byi]) == groups.end())
        groups.push_back(o.by.empty() ? "" : r[byi]);
    for (const std::string& g : groups) {
      CurveRows rows = curve_rows(o, t, path, yi, g, rows_used);
      if (rows.at.empty() && rows.runouts.x.empty()) continue;
      add_curve(o, std::move(rows), column, g, static_cast<int>(curves_drawn++), series);
    }
  }
  if (series.empty()) throw std::runtime_error(path + ": no point that is done has these values");
  spread_curves(o, curves_drawn, series);
  render::PlotOptions p;
  p.width = o.width;
  p.height = o.height;
  p.x_label = o.swap ? y_axis_name(o.y) : axis_name(o.x);
  p.y_label = o.swap ? axis_name(o.x) : y_axis_name(o.y);
  p.title = o.title;
  p.log_x = o.log_x;
  const render::Axis axis = parameter_axis(o, series);
  if (o.swap) p.y_axis = axis;
  else if (!o.log_x) p.x_axis = axis;
  const render::Plot plot = render::draw_plot(series, p);
  render::write_png(o.out, plot.image, {{"Software", software_name()}, {"Plot", "sweep"},
                                        {"Source", path}});
  std::printf("wrote %s (%d x %d px, %zu curves from %zu rows)\n", o.out.c_str(), plot.image.width,
              plot.image.height, curves_drawn, rows_used);
  return 0;
}

}  // namespace

int run_plot(const PlotCommandOptions& o) {
  if (!o.x.empty()) return plot_sweep(o);
  const bool path_plot = o.kind == "stress-path";
  const double unit = o.units == "kgf/cm2" ? 98066.5 : 1e3;  // Pa per shown unit
  const std::string u = o.units == "kgf/cm2" ? "kgf/cm\xc2\xb2" : "kPa";
  std::vector<render::Series> series;
  render::PlotOptions p;
  p.width = o.width;
  p.height = o.height;
  p.x_label = path_plot ? "vertical stress \xcf\x83\xe1\xb5\xa5 [" + u + "]" : "shear strain \xce\xb3 [%]";
  p.y_label = "shear stress \xcf\x84 [" + u + "]";
  for (std::size_t k = 0; k < o.inputs.size(); ++k) {
    const SeriesTable t = read_series_csv(o.inputs[k]);
    const std::vector<double>& tau = t.column("tau_Pa");
    const std::vector<double>& x = path_plot ? t.column("sigma_v_top_Pa") : t.column("gamma");
    const std::vector<double>& cycle = t.column("cycle");
    render::Series s;
    s.label = k < o.labels.size() ? o.labels[k] : std::filesystem::path(o.inputs[k]).parent_path().filename().string();
    for (std::size_t i = 0; i < tau.size(); ++i) {
      s.x.push_back(path_plot ? x[i] / unit : 100.0 * x[i]);
      s.y.push_back(tau[i] / unit);
    }
    // Cyclic runs: the peak of each cycle lettered A, B, C, ... (paper Figs. 8-11).
    const int cycles = cycle.empty() ? 0 : static_cast<int>(*std::max_element(cycle.begin(), cycle.end())) + 1;
    if (cycles > 1)
      for (int c = 0; c < cycles && c < 26; ++c) {
        std::size_t best = 0;
        bool found = false;
        for (std::size_t i = 0; i < tau.size(); ++i)
          if (static_cast<int>(cycle[i]) == c && (!found || tau[i] > tau[best])) {
            best = i;
            found = true;
          }
        if (found) p.markers.push_back({s.x[best], s.y[best], std::string(1, static_cast<char>('A' + c)), k});
      }
    series.push_back(std::move(s));
  }
  p.title = o.title.empty() ? (path_plot ? "stress path" : "stress-strain") : o.title;
  const render::Plot plot = render::draw_plot(series, p);
  render::write_png(o.out, plot.image,
                    {{"Software", software_name()}, {"Plot", o.kind}, {"Units", o.units}});
  std::printf("wrote %s (%d x %d px, %zu series)\n", o.out.c_str(), plot.image.width, plot.image.height,
              series.size());
  return 0;
}

Command plot_command() {
  return {"plot", "Stress-strain or stress-path figure from series.csv files", [](CLI::App& cmd) {
            auto o = std::make_shared<PlotCommandOptions>();
            cmd.add_option("series", o->inputs, "series.csv files (from ovaldem run), or one sweep.csv with --x")
                ->required()
                ->check(CLI::ExistingFile);
            cmd.add_option("--kind", o->kind, "stress-strain (tau vs gamma) or stress-path (tau vs sigma_v)")
                ->check(CLI::IsMember({"stress-strain", "stress-path"}))
                ->capture_default_str();
            cmd.add_option("--units", o->units, "kPa or kgf/cm2")
                ->check(CLI::IsMember({"kPa", "kgf/cm2"}))
                ->capture_default_str();
            cmd.add_option("-o,--out", o->out, "PNG to write")->required();
            cmd.add_option("--labels", o->labels, "legend labels (default: the CSVs' directory names)")->delimiter(',');
            cmd.add_option("--title", o->title, "title");
            cmd.add_option("--width", o->width, "width [px]")->check(CLI::Range(200, 16384))->capture_default_str();
            cmd.add_option("--height", o->height, "height [px]")->check(CLI::Range(200, 16384))->capture_default_str();
            auto* x = cmd.add_option("--x", o->x, "sweep.csv: the parameter on the x axis (e.g. elements.flatness)");
            cmd.add_option("--bars", o->bars,
                           "sweep.csv: bars of the 95% confidence interval of the mean (ci95) or of the rows' range")
                ->check(CLI::IsMember({"ci95", "range"}))
                ->capture_default_str();
            cmd.add_option("--y", o->y,
                           "sweep.csv: the columns to plot (e.g. peak_friction_deg or band_10_90_d,band_erf_d)")
                ->delimiter(',')
                ->needs(x);
            cmd.add_option("--by", o->by, "sweep.csv: a curve per value of this parameter")->needs(x);
            cmd.add_flag("--swap", o->swap, "sweep.csv: the values across, the --x parameter up (e.g. CSR against N_L)")
                ->needs(x);
            cmd.add_flag("--log-x", o->log_x, "sweep.csv: a logarithmic horizontal axis")->needs(x);
            cmd.add_option("--runout", o->runout,
                           "sweep.csv: rows without a value drawn at this column's (e.g. max_cycles: not liquefied)")
                ->needs(x);
            return [o] { return run_plot(*o); };
          }};
}

}  // namespace ovaldem::app
