// SPDX-License-Identifier: MIT
// A study's figure (run/sweep_plot.hpp): the bars of three seeds at two
// values of the parameter against intervals worked by hand, the range bars
// against the samples' extremes, and the two figures told apart; a level
// (--levels) against its mean and interval; the axes' names from the
// columns' labels, or as given (--x-label, --y-label).

#include <gtest/gtest.h>

#include <cmath>

#include "run/series_csv.hpp"
#include "run/sweep_plot.hpp"

namespace ovaldem::run {
namespace {

// Three seeds at flatness 1.0 (20, 22, 27: mean 23, s^2 = 13 / 2) and at
// 0.5 (30, 31, 35: mean 32, s^2 = 7 / 2), one point pending.
const char* kTable =
    "point,state,elements.flatness,seed,peak_friction_deg\n"
    "a,done,1.0,1,20\nb,done,1.0,2,22\nc,done,1.0,3,27\n"
    "d,done,0.5,1,30\ne,done,0.5,2,31\nf,done,0.5,3,35\ng,pending,0.5,4,\n";

SweepPlot figure(const std::string& bars) {
  SweepPlotOptions o;
  o.x = "elements.flatness";
  o.y = {"peak_friction_deg"};
  o.bars = bars;
  o.width = 600;
  o.height = 400;
  return draw_sweep_plot(parse_csv_text(kTable, "sweep.csv"), "sweep.csv", o);
}

// The curve's means, by value of the parameter: {x, mean, lo, hi}.
struct Bar {
  double x, mean, lo, hi;
};
std::vector<Bar> bars_of(const SweepPlot& p) {
  std::vector<Bar> out;
  for (const render::Series& s : p.series)
    if (!s.y_lo.empty())
      for (std::size_t k = 0; k < s.x.size(); ++k) out.push_back({s.x[k], s.y[k], s.y_lo[k], s.y_hi[k]});
  return out;
}

TEST(SweepPlot, BarsAreTheIntervalsOfThreeSeedsWorkedByHand) {
  // Student's t for 2 degrees of freedom has a closed form: t_p = (2p - 1)
  // sqrt(2 / (4p (1 - p))), so t_0.975 = 0.95 sqrt(2 / 0.0975) = 4.3026527;
  // the half widths t s / sqrt(3) are 4.3026527 sqrt(13 / 3) = 8.9566859
  // and 4.3026527 sqrt(7 / 3) = 6.5724106.
  const SweepPlot ci = figure("ci95");
  const std::vector<Bar> b = bars_of(ci);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(ci.rows, 6u);
  const Bar& at_half = b[0].x < b[1].x ? b[0] : b[1];
  const Bar& at_one = b[0].x < b[1].x ? b[1] : b[0];
  EXPECT_NEAR(at_one.x, 1.0, 0.05);  // curves are not spread apart: one curve
  EXPECT_DOUBLE_EQ(at_one.mean, 23.0);
  EXPECT_NEAR(at_one.lo, 23.0 - 8.9566859, 1e-6);
  EXPECT_NEAR(at_one.hi, 23.0 + 8.9566859, 1e-6);
  EXPECT_DOUBLE_EQ(at_half.mean, 32.0);
  EXPECT_NEAR(at_half.lo, 32.0 - 6.5724106, 1e-6);
  EXPECT_NEAR(at_half.hi, 32.0 + 6.5724106, 1e-6);

  // --bars range: the samples' extremes, another figure.
  const SweepPlot range = figure("range");
  const std::vector<Bar> r = bars_of(range);
  ASSERT_EQ(r.size(), 2u);
  const Bar& r_one = r[0].x > r[1].x ? r[0] : r[1];
  const Bar& r_half = r[0].x > r[1].x ? r[1] : r[0];
  EXPECT_EQ(r_one.lo, 20.0);
  EXPECT_EQ(r_one.hi, 27.0);
  EXPECT_EQ(r_half.lo, 30.0);
  EXPECT_EQ(r_half.hi, 35.0);
  EXPECT_NE(ci.plot.image.rgb, range.plot.image.rgb);

  // And the bar is drawn where it says: the pixel column of the mean at
  // flatness 1.0 carries the curve's colour at the interval's top end and
  // not well beyond it.
  const auto [px, top] = ci.plot.pixel(at_one.x, at_one.hi);
  const auto [px2, above] = ci.plot.pixel(at_one.x, at_one.hi + 3.0);
  const render::Image& im = ci.plot.image;
  auto inked = [&](double x, double y) {
    const std::size_t i = 3 * (static_cast<std::size_t>(std::lround(y)) * static_cast<std::size_t>(im.width) +
                               static_cast<std::size_t>(std::lround(x)));
    return im.rgb[i] < 200 || im.rgb[i + 1] < 200 || im.rgb[i + 2] < 200;
  };
  EXPECT_TRUE(inked(px, top + 1.0));
  EXPECT_FALSE(inked(px2, above));
}

// --levels: disks against mu_r as a curve, the ovals at mu_r 0 as a level
// across the figure: its mean and interval worked by hand (the same three
// values as the disks' at flatness 0.5 above), the ovals' rows kept out of
// the curve.
TEST(SweepPlot, LevelsAreHorizontalLinesAtTheMeanAndItsInterval) {
  const char* table =
      "point,state,elements.flatness,material.rolling_friction,peak_friction_deg\n"
      "a,done,1,0,20\nb,done,1,0,22\nc,done,1,0.2,25\nd,done,1,0.2,27\n"
      "e,done,0.5,0,30\nf,done,0.5,0,31\ng,done,0.5,0,35\n";
  SweepPlotOptions o;
  o.x = "material.rolling_friction";
  o.y = {"peak_friction_deg"};
  o.levels = "elements.flatness=0.5";
  o.width = 600;
  o.height = 400;
  const SweepPlot p = draw_sweep_plot(parse_csv_text(table, "sweep.csv"), "sweep.csv", o);
  EXPECT_EQ(p.rows, 7u);
  const std::vector<Bar> b = bars_of(p);
  ASSERT_EQ(b.size(), 2u);  // the disks' two means: the ovals' rows are not on the curve
  EXPECT_DOUBLE_EQ(b[0].mean + b[1].mean, 21.0 + 26.0);
  // The level: three flat lines across the parameter's axis, the last the mean.
  ASSERT_GE(p.series.size(), 3u);
  const render::Series& lo = p.series[p.series.size() - 3];
  const render::Series& hi = p.series[p.series.size() - 2];
  const render::Series& mean = p.series.back();
  EXPECT_EQ(mean.y, (std::vector<double>{32.0, 32.0}));
  EXPECT_NEAR(lo.y[0], 32.0 - 6.5724106, 1e-6);
  EXPECT_NEAR(hi.y[1], 32.0 + 6.5724106, 1e-6);
  EXPECT_TRUE(lo.faint && hi.faint && !mean.faint);
  EXPECT_LT(mean.x[0], 0.0);  // across the whole axis, margins included
  EXPECT_GT(mean.x[1], 0.2);
  EXPECT_NE(mean.label.find("flatness 0.5 (mean of 3"), std::string::npos) << mean.label;
  // --by over two columns: a curve per combination, named by both.
  o.levels.clear();
  o.by = "elements.flatness,material.rolling_friction";
  const SweepPlot by_two = draw_sweep_plot(parse_csv_text(table, "sweep.csv"), "sweep.csv", o);
  EXPECT_EQ(by_two.curves, 3u);  // flatness 1 at mu_r 0 and at 0.2, and flatness 0.5
  EXPECT_EQ(bars_of(by_two).size(), 3u);
  bool named = false;
  for (const render::Series& sr : by_two.series)
    named = named || sr.label.rfind("flatness 0.5, rolling_friction 0 (", 0) == 0;
  EXPECT_TRUE(named);
  o.by.clear();
  // Bad --levels are named.
  for (const char* bad : {"elements.flatness", "=0.5", "nope=1", "elements.flatness=0.3"}) {
    o.levels = bad;
    try {
      draw_sweep_plot(parse_csv_text(table, "sweep.csv"), "sweep.csv", o);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(std::string(e.what()).find("levels") != std::string::npos ||
                  std::string(e.what()).find("nope") != std::string::npos)
          << e.what();
    }
  }
}

TEST(SweepPlot, AxesAreNamedByTheirColumnsUnlessNamedByHand) {
  const SweepPlot by_columns = figure("ci95");
  EXPECT_EQ(by_columns.x_label, "flatness (short / long axis)");
  EXPECT_EQ(by_columns.y_label, "mobilised friction angle, peak [\xc2\xb0]");
  SweepPlotOptions o;
  o.x = "elements.flatness";
  o.y = {"peak_friction_deg"};
  o.x_label = "shape";
  o.y_label = "friction at the peak [deg]";
  const SweepPlot named = draw_sweep_plot(parse_csv_text(kTable, "sweep.csv"), "sweep.csv", o);
  EXPECT_EQ(named.x_label, "shape");
  EXPECT_EQ(named.y_label, "friction at the peak [deg]");
  EXPECT_EQ(named.rows, by_columns.rows);
}

}  // namespace
}  // namespace ovaldem::run
