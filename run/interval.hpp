// SPDX-License-Identifier: MIT
#pragma once
// How sure a number from a few seeds is: the mean of a sample with its
// confidence interval (Student's t), and the difference of two samples'
// means with its interval (Welch: the two need not share a variance or a
// size). The studies' tables and comparisons (sweep.md, sweep --compare)
// and the plots of sweep.csv use them.

#include <cstddef>
#include <vector>

namespace ovaldem::run {

// The quantile of Student's t distribution with `dof` degrees of freedom
// (> 0, not necessarily whole): the t with P(T <= t) = p, for p in (0, 1).
// Computed from the regularised incomplete beta function, to 1e-12.
double student_t_quantile(double p, double dof);

struct SampleMean {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;          // sample standard deviation (n - 1); 0 for n = 1
  double half_width = 0.0;  // of the confidence interval mean +- half_width; NaN for n < 2
};
// Throws std::invalid_argument for an empty sample.
SampleMean sample_mean(const std::vector<double>& xs, double confidence = 0.95);

struct MeanDifference {
  double difference = 0.0;  // mean(a) - mean(b)
  double half_width = 0.0;  // of its confidence interval; NaN unless both have n >= 2
  double dof = 0.0;         // Welch-Satterthwaite degrees of freedom
};
MeanDifference mean_difference(const std::vector<double>& a, const std::vector<double>& b, double confidence = 0.95);

}  // namespace ovaldem::run
