// SPDX-License-Identifier: MIT
// How sure a study's numbers are (run/interval.hpp): Student's t quantiles
// against the printed tables and against an independent integration of the
// t density; a sample's interval and Welch's difference of two samples
// against hand computations; and both through sweep.md and sweep --compare
// on a small study whose points' summaries are written by the test.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "run/interval.hpp"
#include "run/json_file.hpp"
#include "run/point_status.hpp"
#include "run/shared_specimen.hpp"
#include "run/study_file.hpp"
#include "run/sweep_table.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

// P(0 <= T <= t) by Simpson's rule on the t density (no incomplete beta).
double t_mass(double t, double dof) {
  const double c =
      std::exp(std::lgamma(0.5 * (dof + 1.0)) - std::lgamma(0.5 * dof)) / std::sqrt(dof * std::numbers::pi);
  auto density = [&](double x) { return c * std::pow(1.0 + x * x / dof, -0.5 * (dof + 1.0)); };
  const int n = 20000;
  const double h = t / n;
  double s = density(0.0) + density(t);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * density(k * h);
  return s * h / 3.0;
}
double t_quantile_by_integration(double p, double dof) {
  double lo = 0.0, hi = 100.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (0.5 + t_mass(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Interval, StudentQuantilesMatchTheTablesAndAnIntegration) {
  // Two-sided 95%: the 0.975 quantile (printed tables to three decimals).
  const std::pair<double, double> table[] = {{1, 12.706}, {2, 4.303},  {3, 3.182},  {4, 2.776},
                                             {5, 2.571},  {10, 2.228}, {30, 2.042}, {1e7, 1.960}};
  for (const auto& [dof, t] : table) EXPECT_NEAR(student_t_quantile(0.975, dof), t, 6e-4) << dof;
  for (const double dof : {2.0, 3.7231, 7.5})
    for (const double p : {0.9, 0.975})
      EXPECT_NEAR(student_t_quantile(p, dof), t_quantile_by_integration(p, dof), 1e-6) << dof << " " << p;
  EXPECT_DOUBLE_EQ(student_t_quantile(0.025, 4.0), -student_t_quantile(0.975, 4.0));
}

TEST(Interval, SampleAndWelchDifferenceByHand) {
  // a: mean 22, sd 2; half width t(0.975, 2) 2 / sqrt(3).
  const SampleMean a = sample_mean({20.0, 22.0, 24.0});
  EXPECT_EQ(a.n, 3u);
  EXPECT_DOUBLE_EQ(a.mean, 22.0);
  EXPECT_DOUBLE_EQ(a.sd, 2.0);
  EXPECT_NEAR(a.half_width, 4.302653 * 2.0 / std::sqrt(3.0), 1e-5);
  EXPECT_TRUE(std::isnan(sample_mean({5.0}).half_width));
  // b: mean 32, sd sqrt(7). Welch: variances of the means 4/3 and 7/3,
  // dof = (11/3)^2 / ((4/3)^2 / 2 + (7/3)^2 / 2) = 3.72308.
  const MeanDifference d = mean_difference({20.0, 22.0, 24.0}, {30.0, 31.0, 35.0});
  EXPECT_DOUBLE_EQ(d.difference, -10.0);
  EXPECT_NEAR(d.dof, (121.0 / 9.0) / ((16.0 / 9.0) / 2.0 + (49.0 / 9.0) / 2.0), 1e-12);
  EXPECT_NEAR(d.half_width, t_quantile_by_integration(0.975, d.dof) * std::sqrt(11.0 / 3.0), 1e-5);
}

// A study of the tests' tiny case, two flatnesses x three seeds, whose
// points' summaries say peak_friction_deg = the values above: sweep.md and
// sweep --compare give the same intervals.
class StudyIntervals : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "study.toml") << "name = \"intervals\"\nbase = \"" << OVALDEM_SOURCE_DIR
                                       << "/tests/cases/tiny-shear.toml\"\n[axes]\n\"elements.flatness\" = [1.0, 0.5]\n"
                                          "seed = [1, 2, 3]\n";
    study_ = load_study((dir_ / "study.toml").string());
    const double friction[2][3] = {{20.0, 22.0, 24.0}, {30.0, 31.0, 35.0}};
    for (std::size_t k = 0; k < study_.points.size(); ++k) {
      const fs::path point = dir_ / "out" / study_.points[k].name;
      fs::create_directories(point);
      write_json_file((point / "summary.json").string(), {{"peak_friction_deg", friction[k / 3][k % 3]}});
      std::ofstream(point / "final.state") << "";
    }
  }
  const test::TempDir temp_{"ovaldem_intervals"};
  const fs::path& dir_ = temp_.path();
  Study study_;
};

TEST_F(StudyIntervals, SweepMdAndCompareGiveTheHandIntervals) {
  ASSERT_EQ(study_.points.size(), 6u);
  EXPECT_EQ(collect_sweep(study_, dir_ / "out"), 6);
  std::ifstream md_file(dir_ / "out" / "sweep.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  // 22 +- 2, [22 - 4.968, 22 + 4.968]; 32 +- 2.646, [32 -+ 4.303 sqrt(7/3)].
  EXPECT_NE(md.find("| 1 | 3 | 22 ± 2 [17.03, 26.97] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.5 | 3 | 32 ± 2.646 [25.43, 38.57] |"), std::string::npos) << md;

  ::testing::internal::CaptureStdout();
  compare_sweep(study_, dir_ / "out", "elements.flatness=1.0,0.5");
  const std::string out = ::testing::internal::GetCapturedStdout();
  const MeanDifference d = mean_difference({20.0, 22.0, 24.0}, {30.0, 31.0, 35.0});
  char expected[128];
  std::snprintf(expected, sizeof expected, "-10 [%.4g, %.4g]", -10.0 - d.half_width, -10.0 + d.half_width);
  EXPECT_NE(out.find("peak_friction_deg"), std::string::npos) << out;
  EXPECT_NE(out.find(expected), std::string::npos) << out << "\nexpected " << expected;

  for (const char* bad : {"flatness=1,0.5", "elements.flatness=1,0.3", "elements.flatness"}) {
    try {
      compare_sweep(study_, dir_ / "out", bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::runtime_error& e) {
      std::printf("%s: %s\n", bad, e.what());
    }
  }
}

}  // namespace
}  // namespace ovaldem::run
